// The work of one control cycle, end to end, for a machine file: the interpolator's next setpoint on
// a NURBS, the machine's inverse kinematics seeded with the previous joints, and the CANopen frames
// of the cycle (one RPDO1 per drive, then SYNC). Each cycle is timed on its own over a million
// cycles at SCHED_FIFO when the process may (as the real-time loop runs them), so that the max is the
// code's and not the other jobs' on a shared machine; counters are p50/p99/max in microseconds and the
// highest cycle rate whose p99 (and max) cost still leaves 90 % of the cycle idle.
#include <benchmark/benchmark.h>
#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "hal/CanOpenIds.hpp"
#include "hal/CspPdo.hpp"
#include "hal/DriveMapping.hpp"
#include "tools/machine-file/MachineFile.hpp"
#include "planner/trajectory/BlockInterpolator.hpp"
#include "planner/geometry/ReferenceCurves.hpp"
#include "planner/lookahead/SCurveProfile.hpp"

namespace nurbsd::bench {
namespace {

constexpr long cycles = 1'000'000;
constexpr double cycle_s = 1e-3;

std::string machine(const char* file) { return std::string(NURBSD_SOURCE_DIR) + "/machines/" + file; }

// The paper's circle scaled to `radius` and moved to the machine's work offset (G54).
planner::Nurbs circle_at(const Eigen::Vector3d& centre, double radius) {
  const planner::Nurbs c = planner::yang_red_circle();
  std::vector<Eigen::Vector3d> points;
  for (const Eigen::Vector3d& p : c.points()) points.push_back(centre + p * (radius / 200.0));
  return planner::Nurbs(c.degree(), points, c.weights(), c.knots());
}

// 1000 counts per mm or per degree; machine files carry no [[drives]] yet.
std::vector<hal::DriveMapping> drives_for(const kinematics::Kinematics& k) {
  std::vector<hal::DriveMapping> drives;
  for (int i = 0; i < k.joint_count(); ++i) {
    const bool revolute = k.joints()[i].type == kinematics::JointType::revolute;
    drives.push_back({static_cast<std::uint8_t>(i + 1), k.joints()[i].name, static_cast<std::size_t>(i),
                      revolute ? 1000.0 * 180.0 / M_PI : 1000.0, 1, 0});
  }
  return drives;
}

// SCHED_FIFO for the timed cycles, back to normal scheduling afterwards.
class FifoScope {
 public:
  FifoScope() {
    sched_param p{};
    p.sched_priority = 80;
    granted_ = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p) == 0;
  }
  ~FifoScope() {
    sched_param p{};
    if (granted_) pthread_setschedparam(pthread_self(), SCHED_OTHER, &p);
  }
  bool granted() const { return granted_; }

 private:
  bool granted_ = false;
};

void run_machine(benchmark::State& state, const char* file, const Eigen::Vector3d& centre, double radius) {
  const kinematics::MachineKinematics mk = machine::load_machine_kinematics(machine(file));
  const kinematics::Kinematics& k = *mk.kinematics;
  const planner::Nurbs curve = circle_at(centre, radius);
  const planner::ArcLengthTable table(curve);
  planner::SCurveProfile profile;
  planner::SCurveProfile::calculate({table.length(), 0, 0, {100.0, 1000.0, 20000.0}}, profile);
  const std::vector<hal::DriveMapping> drives = drives_for(k);

  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = mk.tool_orientation.toRotationMatrix();
  kinematics::JointVector seed(k.joint_count()), q(k.joint_count());
  pose.translation() = curve.point(curve.u_begin());
  seed.setZero();
  if (k.joint_count() == 6) seed << 0.0, -1.2, 1.6, 0.0, 1.2, 0.0;  // KR6 elbow-up, wrist flipped down
  for (int attempt = 0; attempt < 2; ++attempt) k.inverse(pose, seed, seed);  // settle on the branch
  std::array<hal::CanFrame, 8> frames{};
  std::vector<std::int64_t> ns(cycles);
  long failures = 0;

  bool fifo = false;
  for (auto _ : state) {
    const FifoScope scope;
    fifo = scope.granted();
    std::optional<planner::BlockInterpolator> interpolator;
    interpolator.emplace(table, profile, planner::BlockInterpolator::Options{cycle_s, 0.0, {}});
    for (long i = 0; i < cycles; ++i) {
      // A real-time loop sleeps between cycles; without a pause now and then the kernel's RT throttling
      // (0.95 s of every 1 s) would stop this busy loop for 50 ms and show up as the max.
      if (i % 20000 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(2));
      // Restarting the block is planning, done ahead of the cycle; it is not timed.
      if (interpolator->done()) interpolator.emplace(table, profile, planner::BlockInterpolator::Options{cycle_s, 0.0, {}});
      const auto t0 = std::chrono::steady_clock::now();
      const planner::Setpoint sp = interpolator->next();
      pose.translation() = sp.point;
      if (k.inverse(pose, seed, q)) {
        seed = q;
      } else {
        ++failures;
      }
      std::size_t n = 0;
      for (const hal::DriveMapping& d : drives)
        frames[n++] = hal::encode_rpdo1(d.node, {0x000F, d.to_counts(seed[d.joint_index]).value_or(0)});
      frames[n++] = hal::CanFrame{.id = hal::cob::sync};
      benchmark::DoNotOptimize(frames.data());
      ns[i] = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0).count();
    }
  }
  std::sort(ns.begin(), ns.end());
  const double p50 = ns[cycles / 2] * 1e-3, p99 = ns[cycles * 99 / 100] * 1e-3, max = ns.back() * 1e-3;
  state.counters["p999_us"] = ns[cycles * 999 / 1000] * 1e-3;
  state.counters["p50_us"] = p50;
  state.counters["p99_us"] = p99;
  state.counters["max_us"] = max;
  // 90 % idle: the cycle's work fits in a tenth of the period.
  state.counters["rate_90idle_p99_hz"] = 0.1 / (p99 * 1e-6);
  state.counters["rate_90idle_max_hz"] = 0.1 / (max * 1e-6);
  state.counters["ik_failures"] = static_cast<double>(failures);
  state.counters["cycles"] = static_cast<double>(cycles);
  state.counters["sched_fifo"] = fifo ? 1 : 0;
}

void BM_CycleGantry(benchmark::State& state) {
  run_machine(state, "gantry-xyz.toml", {300.0, 300.0, -75.0}, 200.0);
}
void BM_CycleKr6(benchmark::State& state) { run_machine(state, "kr6r900.toml", {500.0, 0.0, 250.0}, 100.0); }

BENCHMARK(BM_CycleGantry)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CycleKr6)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace nurbsd::bench

BENCHMARK_MAIN();
