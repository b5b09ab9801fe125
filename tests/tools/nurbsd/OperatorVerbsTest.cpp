// The operator's verbs in-process on the gantry (machines/gantry-xyz.toml: soft limits X 10..590 mm)
// with simulated drives on the loopback bus, as `nurbsd --bus sim` runs them: e-stop, jogs (dead-man,
// soft limits), MDI. What the drives were sent is read off the bus by an independent node (SYNC,
// RPDO1 controlword + target, TPDO1 statusword), one value per cycle.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

#include <fmt/format.h>

#include "hal/Cia402State.hpp"
#include "hal/CspPdo.hpp"
#include "hal/LittleEndian.hpp"
#include "tests/tools/nurbsd/ExecutorOnSimulatedDrives.hpp"
#include "tests/tools/nurbsd/SimulatedExecutor.hpp"

namespace {

using namespace std::chrono_literals;
using nurbsd::daemon::ExecutorSnapshot;
using nurbsd::daemon::MotionJobExecutor;
using nurbsd::daemon::ProgramText;

ProgramText program(std::string name, std::string text) { return {std::move(name), {}, std::move(text)}; }

// Every SYNC, RPDO1 and TPDO1 on the segment, in order, as an independent node sees them.
class BusRecorder {
 public:
  struct Cycle {
    std::map<int, std::uint16_t> controlword;  // node -> sent after this SYNC's predecessor... (RPDO1)
    std::map<int, std::int32_t> target;
    std::map<int, std::uint16_t> statusword;   // TPDO1 answering this SYNC
  };
  explicit BusRecorder(std::shared_ptr<nurbsd::hal::CanBus> bus) : bus_(std::move(bus)) {
    thread_ = std::jthread([this](std::stop_token stop) {
      nurbsd::hal::CanFrame f;
      while (!stop.stop_requested()) {
        if (!bus_->wait_readable(2'000'000)) continue;
        std::lock_guard lock(mutex_);
        while (bus_->receive(f)) take(f);
      }
    });
  }
  ~BusRecorder() { thread_.request_stop(); }
  std::vector<Cycle> cycles() {
    std::lock_guard lock(mutex_);
    return cycles_;
  }

 private:
  // Cycle k: the TPDOs after SYNC k, then the RPDOs the master sends after SYNC k+1... kept per
  // SYNC: a frame belongs to the last SYNC seen before it.
  void take(const nurbsd::hal::CanFrame& f) {
    if (f.id == 0x080) {
      cycles_.emplace_back();
      return;
    }
    if (cycles_.empty()) return;
    if (f.id > 0x200 && f.id < 0x280 && f.dlc >= 6) {
      cycles_.back().controlword[int(f.id - 0x200)] = nurbsd::hal::le::get<std::uint16_t>(&f.data[0]);
      cycles_.back().target[int(f.id - 0x200)] = nurbsd::hal::le::get<std::int32_t>(&f.data[2]);
    } else if (auto t = nurbsd::hal::decode_tpdo1(f)) {
      cycles_.back().statusword[t->node] = t->statusword;
    }
  }
  std::shared_ptr<nurbsd::hal::CanBus> bus_;
  std::mutex mutex_;
  std::vector<Cycle> cycles_;
  std::jthread thread_;
};

class OperatorVerbs : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { executor_ = nurbsd::daemon::test::simulated_executor(NURBSD_GANTRY_TOML, drives_); }
  static void TearDownTestSuite() {
    delete executor_;
    executor_ = nullptr;
    drives_.reset();
  }
  void SetUp() override {
    ExecutorSnapshot s = poll();
    if (!s.fault.empty()) ASSERT_TRUE(executor_->reset().ok);
    poll_until([](const ExecutorSnapshot& x) { return x.feed_mm_s == 0.0; });
  }
  static ExecutorSnapshot poll() { return nurbsd::daemon::test::poll(*executor_); }
  template <typename F>
  static ExecutorSnapshot poll_until(F done, std::chrono::milliseconds timeout = 20s) {
    return nurbsd::daemon::test::poll_until(*executor_, done, timeout);
  }
  static ExecutorSnapshot wait_end() {
    return poll_until([](const ExecutorSnapshot& x) { return x.finished || !x.fault.empty(); });
  }
  // Machine X of joint X (sign +1, offset 0 in the machine file).
  static double machine_x() { return poll().joints.at(0); }

  static MotionJobExecutor* executor_;
  static std::shared_ptr<nurbsd::daemon::SimulatedDrives> drives_;
};

MotionJobExecutor* OperatorVerbs::executor_ = nullptr;
std::shared_ptr<nurbsd::daemon::SimulatedDrives> OperatorVerbs::drives_;

constexpr double hz = 1000.0;            // [cycle] hz
constexpr double path_accel = 1500.0;    // [path] max_accel_mm_s2
constexpr double path_jerk = 50000.0;    // [path] max_jerk_mm_s3
constexpr double counts_per_mm = 1000.0;

TEST_F(OperatorVerbs, EStopMidMovePutsEveryDriveInQuickStopWithinTwoCycles) {
  ASSERT_TRUE(executor_->load(program("long.ngc", "G21 G90 G54 G64\nG1 X-200 Y-100 F9000\nG1 X200 Y100\nM2\n")).ok);
  ASSERT_TRUE(executor_->start().ok);
  poll_until([](const ExecutorSnapshot& x) { return x.line == 3 && x.feed_mm_s > 100.0; });
  BusRecorder bus(drives_->attach());
  std::this_thread::sleep_for(50ms);
  ASSERT_TRUE(executor_->emergency_stop().ok);
  const auto s = poll_until([](const ExecutorSnapshot& x) { return !x.fault.empty(); }, 2s);
  EXPECT_EQ(s.fault, "e-stop");
  std::this_thread::sleep_for(100ms);
  const auto cycles = bus.cycles();
  // The first cycle whose RPDOs carry a quick stop, and the first whose TPDOs show every drive in it.
  std::optional<std::size_t> sent, stopped;
  for (std::size_t k = 0; k < cycles.size(); ++k) {
    const auto& c = cycles[k];
    if (!sent && c.controlword.size() == 4) {
      bool all = true;
      for (const auto& [node, cw] : c.controlword) all = all && (cw & 0x0006) == 0x0002;
      if (all) sent = k;
    }
    if (sent && !stopped && c.statusword.size() == 4) {
      bool all = true;
      // A drive standing still ends its quick stop at once (option code 2: then switch on disabled).
      for (const auto& [node, sw] : c.statusword) {
        const auto state = nurbsd::hal::decode_statusword(sw);
        all = all && (state == nurbsd::hal::Cia402State::quick_stop_active ||
                      state == nurbsd::hal::Cia402State::switch_on_disabled);
      }
      if (all) stopped = k;
    }
  }
  ASSERT_TRUE(sent) << "no RPDO carried the quick stop";
  ASSERT_TRUE(stopped) << "the drives never reported quick stop active";
  // The RPDO sent in the e-stop's cycle is applied at the next SYNC, whose TPDO reports it.
  EXPECT_LE(*stopped - *sent, 2u);
  RecordProperty("estop_cycles_to_quick_stop_active", int(*stopped - *sent));
  // Latched: nothing starts until reset.
  EXPECT_FALSE(executor_->start().ok);
  EXPECT_FALSE(executor_->jog("X 10").ok);
  ASSERT_TRUE(executor_->reset().ok);
}

TEST_F(OperatorVerbs, ContinuousJogStopsOnTheJerkLimitedRampWhenTheKeepAliveStops) {
  const double v = 100.0;
  const double x0 = machine_x();
  BusRecorder bus(drives_->attach());
  ASSERT_TRUE(executor_->jog("X -100").ok);
  const auto until = std::chrono::steady_clock::now() + 400ms;
  std::chrono::steady_clock::time_point last_keep_alive;
  while (std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(40ms);
    poll();
    ASSERT_TRUE(executor_->jog("X -100").ok);
    last_keep_alive = std::chrono::steady_clock::now();
  }
  const auto s = wait_end();
  ASSERT_TRUE(s.fault.empty()) << s.fault;
  std::this_thread::sleep_for(30ms);
  // X's targets, one per cycle, in mm.
  std::vector<double> x;
  for (const auto& c : bus.cycles())
    if (auto t = c.target.find(1); t != c.target.end()) x.push_back(t->second / counts_per_mm);
  ASSERT_GT(x.size(), 600u);
  // Velocity over 10-cycle windows (the targets carry 1 um).
  auto speed = [&](std::size_t k) { return (x[k - 10] - x[k]) * hz / 10.0; };
  std::size_t cruise = 0, half = 0;
  for (std::size_t k = 10; k < x.size(); ++k) {
    if (std::abs(speed(k) - v) < 0.2) cruise = k;
    if (cruise && !half && speed(k) < v / 2) half = k;
  }
  ASSERT_GT(cruise, 100u);
  ASSERT_GT(half, cruise);
  // The line at v before the stop, and where the stop ends.
  const double x_cruise = x[cruise];
  const double x_final = x.back();
  // The half-speed time, between windows; the window's centre is 5 cycles back.
  const double k_half = double(half) - 5.0 - (v / 2 - speed(half)) / (speed(half - 1) - speed(half));
  // Jerk-limited stop from v at rest acceleration: T = v/a + a/j, distance v T / 2, symmetric about T/2.
  const double T = v / path_accel + path_accel / path_jerk;
  const double expected = v * T / 2.0;
  const double start_k = k_half - T / 2.0 * hz;
  const double x_start = x_cruise - v * (start_k - double(cruise)) / hz;
  const double measured = x_start - x_final;
  EXPECT_NEAR(measured, expected, 0.02) << "stop distance";
  RecordProperty("jog_stop_distance_mm", std::to_string(measured));
  RecordProperty("jog_stop_distance_expected_mm", std::to_string(expected));
  EXPECT_LT(x_final, x0);
}

TEST_F(OperatorVerbs, JogIntoTheSoftLimitStopsAtItSmoothly) {
  // Close to the soft limit X = 590 first, then a continuous jog into it.
  const double x0 = machine_x();
  ASSERT_TRUE(executor_->jog(fmt::format("X 200 {:.6f}", 560.0 - x0)).ok);
  ASSERT_TRUE(wait_end().fault.empty());
  EXPECT_NEAR(machine_x(), 560.0, 1e-6);
  ASSERT_TRUE(executor_->jog("X 150").ok);
  for (int i = 0; i < 60; ++i) {
    std::this_thread::sleep_for(40ms);
    poll();
    if (!executor_->jog("X 150").ok) break;  // the jog ended at the limit
  }
  const auto s = wait_end();
  ASSERT_TRUE(s.fault.empty()) << s.fault;
  EXPECT_NEAR(machine_x(), 590.0, 1e-6);
  RecordProperty("soft_limit_stop_error_mm", std::to_string(std::abs(machine_x() - 590.0)));
  // At the limit: further on is refused with the reason, back is fine.
  const auto again = executor_->jog("X 10");
  EXPECT_FALSE(again.ok);
  EXPECT_NE(again.message.find("soft limit"), std::string::npos) << again.message;
  ASSERT_TRUE(executor_->jog("X 100 -250").ok);
  ASSERT_TRUE(wait_end().fault.empty());
}

TEST_F(OperatorVerbs, BadJogsAndMdiAreRefusedWithTheReasonAndNothingMoves) {
  const auto before = poll().joints;
  const std::vector<std::pair<std::string, std::string>> jogs{
      {"Q 10", "unknown axis 'Q'"},
      {"X nan", "finite"},
      {"X 10 nan", "finite"},
      {"X 10 1000", "beyond its soft limit"},
      {"X 900", "above the axis's"},
      {"tool X 10", "no tool frame"},
      {"X", "expected"},
  };
  for (const auto& [argument, why] : jogs) {
    const auto r = executor_->jog(argument);
    EXPECT_FALSE(r.ok) << argument;
    EXPECT_NE(r.message.find(why), std::string::npos) << argument << ": " << r.message;
  }
  const auto bad = executor_->mdi("G1 X10 F600 | G1 X20 Q5");
  EXPECT_FALSE(bad.ok);
  EXPECT_TRUE(bad.message.starts_with("mdi:2:")) << bad.message;
  const auto far = executor_->mdi("G90 G1 X295 F600");  // machine X 595, beyond the soft limit 590
  EXPECT_FALSE(far.ok);
  EXPECT_NE(far.message.find("axis X"), std::string::npos) << far.message;
  EXPECT_NE(far.message.find("soft limit"), std::string::npos) << far.message;
  std::this_thread::sleep_for(50ms);
  EXPECT_EQ(poll().joints, before);
}

TEST_F(OperatorVerbs, MdiRunsFromWhereTheMachineStandsAndKeepsItsModalState) {
  const double x0 = machine_x();
  ASSERT_TRUE(executor_->mdi("G91 G1 X10 F1200").ok);
  ASSERT_TRUE(wait_end().fault.empty());
  EXPECT_NEAR(machine_x(), x0 + 10.0, 1e-6);
  // G91 and F1200 still hold: a second MDI of only an axis word moves by it again.
  ASSERT_TRUE(executor_->mdi("G1 X-4 | X-1").ok);
  ASSERT_TRUE(wait_end().fault.empty());
  EXPECT_NEAR(machine_x(), x0 + 5.0, 1e-6);
  ASSERT_TRUE(executor_->mdi("G90 G1 X0 Y0").ok);  // program zero: G54 X 300, Y 300
  ASSERT_TRUE(wait_end().fault.empty());
  EXPECT_NEAR(machine_x(), 300.0, 1e-6);
}

TEST_F(OperatorVerbs, LoadRefusesAProgramBeyondTheSoftLimitsAtItsLineNamingTheAxis) {
  // Program Y 292 = machine 592: inside the travel (600), beyond the soft limit (590).
  const auto r = executor_->load(program("soft.ngc", "G21 G90 G54\nG1 X10 F3000\nG1 Y292\nM2\n"));
  ASSERT_FALSE(r.ok);
  EXPECT_TRUE(r.message.starts_with("soft.ngc:3:1:")) << r.message;
  EXPECT_NE(r.message.find("axis Y"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("soft limit 590.000 mm"), std::string::npos) << r.message;
}


// The X and Y1 targets (counts) of each cycle from the last cycle standing at (x, y) mm (machine),
// consecutive repeats as one.
std::vector<std::pair<std::int32_t, std::int32_t>> targets_from(const std::vector<BusRecorder::Cycle>& cycles, double x,
                                                                double y) {
  std::vector<std::pair<std::int32_t, std::int32_t>> all;
  for (const auto& c : cycles) {
    const auto a = c.target.find(1), b = c.target.find(2);
    if (a != c.target.end() && b != c.target.end()) all.emplace_back(a->second, b->second);
  }
  std::size_t from = all.size();
  for (std::size_t k = 0; k < all.size(); ++k)
    if (all[k] == std::pair{std::int32_t(std::lround(x * counts_per_mm)), std::int32_t(std::lround(y * counts_per_mm))})
      from = k;
  std::vector<std::pair<std::int32_t, std::int32_t>> out;
  for (std::size_t k = from; k < all.size(); ++k)
    if (out.empty() || out.back() != all[k]) out.push_back(all[k]);
  return out;
}

TEST_F(OperatorVerbs, RunFromALineMatchesTheFullRunFromThatLine) {
  const char* steps = "G21 G90 G17 G54 G61\nG1 X10 Y0 Z0 F1200\nG1 X30 Y5\nG1 X30 Y25\nG1 X5 Y25\nM2\n";
  // The full run.
  ASSERT_TRUE(executor_->load(program("steps.ngc", steps)).ok);
  std::vector<BusRecorder::Cycle> full;
  {
    BusRecorder bus(drives_->attach());
    ASSERT_TRUE(executor_->start().ok);
    ASSERT_TRUE(wait_end().fault.empty());
    std::this_thread::sleep_for(50ms);
    full = bus.cycles();
  }
  // Elsewhere, then from line 4: checked first (nothing moves), then run.
  ASSERT_TRUE(executor_->mdi("G90 G0 X50 Y40 Z10").ok);
  ASSERT_TRUE(wait_end().fault.empty());
  ASSERT_TRUE(executor_->load(program("steps.ngc", steps)).ok);
  const auto before = poll().joints;
  const auto check = executor_->start_at(4, true);
  ASSERT_TRUE(check.ok) << check.message;
  EXPECT_NE(check.message.find("approach up to Z 0.000, across to X 330.000 Y 305.000, down to Z -75.000"),
            std::string::npos)
      << check.message;
  std::this_thread::sleep_for(50ms);
  EXPECT_EQ(poll().joints, before) << "check moves nothing";
  std::vector<BusRecorder::Cycle> resumed;
  {
    BusRecorder bus(drives_->attach());
    const auto started = executor_->start_at(4, false);
    ASSERT_TRUE(started.ok) << started.message;
    ASSERT_TRUE(wait_end().fault.empty());
    std::this_thread::sleep_for(50ms);
    resumed = bus.cycles();
  }
  const auto a = targets_from(full, 330.0, 305.0), b = targets_from(resumed, 330.0, 305.0);
  ASSERT_GT(a.size(), 100u);
  EXPECT_EQ(a.size(), b.size());
  std::int32_t worst = 0;
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k)
    worst = std::max({worst, std::abs(a[k].first - b[k].first), std::abs(a[k].second - b[k].second)});
  EXPECT_EQ(worst, 0) << "counts; " << check.message;
  RecordProperty("run_from_line_worst_counts", worst);
  // Out of range and a KRL-only machine's refusal come with the reason.
  EXPECT_FALSE(executor_->start_at(99, true).ok);
  // Inside a cutter-compensated contour the tool's place depends on the moves around the line: refused.
  ASSERT_TRUE(executor_->load(program("comp.ngc", "G21 G90 G17 G54\nG0 X0 Y-10 Z0\nG41 D1\nG1 X0 Y0 F1200\n"
                                                  "G1 X20\nG1 Y20\nG40\nG1 X30 Y30\nM2\n"))
                  .ok);
  const auto inside = executor_->start_at(5, true);
  EXPECT_FALSE(inside.ok);
  EXPECT_NE(inside.message.find("cutter radius compensation (G41/G42) is on there"), std::string::npos)
      << inside.message;
  EXPECT_TRUE(executor_->start_at(8, true).ok);
}

}  // namespace
