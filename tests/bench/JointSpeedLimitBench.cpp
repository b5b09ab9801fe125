// What the joints' limits cost the planner per move on the KR6 R900: JointSpeedLimit over one
// cubic G06.2 hook of 216 mm near G54 (the one NurbsPlanJointLimitsTest plans), with the tool
// fixed and with it turning along the tangent, beside the Cartesian curve_speed_limits of the same
// table. Counters: intervals and mm per move.
#include <benchmark/benchmark.h>

#include <numbers>

#include "tools/machine-file/MachineFile.hpp"
#include "planner/limits/CurveSpeedLimit.hpp"
#include "planner/joints/JointSpeedLimit.hpp"
#include "planner/geometry/Nurbs.hpp"

namespace nurbsd::planner {
namespace {

const Eigen::Vector3d kG54(500, 0, 250);
const Eigen::Quaterniond kDown(Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitY()));

const kinematics::MachineKinematics& kr6() {
  static const kinematics::MachineKinematics m = machine::load_machine_kinematics(std::string(NURBSD_SOURCE_DIR) + "/machines/kr6r900.toml");
  return m;
}

struct Hook {
  Nurbs curve;
  ArcLengthTable table;
  std::unique_ptr<RotationalInterpolation> tangent;
  Hook()
      : curve(3,
              {kG54, kG54 + Eigen::Vector3d(-26.5, 0, 0), kG54 + Eigen::Vector3d(-53, 0, 0),
               kG54 + Eigen::Vector3d(-79.5, 39.75, 0), kG54 + Eigen::Vector3d(-39.75, 79.5, 0),
               kG54 + Eigen::Vector3d(0, 79.5, 0), kG54 + Eigen::Vector3d(39.75, 79.5, 0)},
              std::vector<double>(7, 1.0), {0, 0, 0, 0, 0.25, 0.5, 0.75, 1, 1, 1, 1}),
        table(curve),
        tangent(make_rotational_interpolation(
            {OrientationMode::x_tangent_pose, kDown, kDown, table.length(), TangentReference{}}, curve)) {}
};

const Hook& hook() {
  static const Hook h;
  return h;
}

void counters(benchmark::State& state) {
  state.counters["intervals"] = static_cast<double>(hook().table.intervals().size());
  state.counters["mm"] = hook().table.length();
}

void BM_JointSpeedLimitFixedTool(benchmark::State& state) {
  for (auto _ : state) {
    JointSpeedLimit limit(*kr6().kinematics, kDown, {1000.0});
    benchmark::DoNotOptimize(limit.limits(hook().table, nullptr, 1));
  }
  counters(state);
}
BENCHMARK(BM_JointSpeedLimitFixedTool)->Unit(benchmark::kMicrosecond);

void BM_JointSpeedLimitTangentTool(benchmark::State& state) {
  // The first move starts at the fixed orientation; this hook starts along -X, where the tool X points.
  for (auto _ : state) {
    JointSpeedLimit limit(*kr6().kinematics, kDown, {1000.0});
    benchmark::DoNotOptimize(limit.limits(hook().table, hook().tangent.get(), 1));
  }
  counters(state);
}
BENCHMARK(BM_JointSpeedLimitTangentTool)->Unit(benchmark::kMicrosecond);

void BM_CurveSpeedLimitSameTable(benchmark::State& state) {
  MotionLimits limits;
  limits.tolerance_mm = 0.01;
  limits.max_accel_mm_s2 = 1000;
  for (auto _ : state) benchmark::DoNotOptimize(curve_speed_limits(hook().table, limits));
  counters(state);
}
BENCHMARK(BM_CurveSpeedLimitSameTable)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace nurbsd::planner

BENCHMARK_MAIN();
