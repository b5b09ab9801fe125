// A job with a tool change, the spindle, coolant and a program stop, run by MotionJobExecutor on
// `--bus sim` (the gantry's machine file: four axis drives, the spindle drive on node 5 in profile
// velocity mode, the CiA 401 I/O node 6): the job stands at M6 and at M0 until resumed, not a setpoint
// moving meanwhile; the spindle drive's target velocity, read over SDO by an independent node on the
// bus, reaches 12000 rpm before the first cut moves and the cut waits until the drive reports that
// speed; the flood output is set for the cuts and cleared at the end; an abort stops the spindle.
#include "tools/nurbsd/MotionJobExecutor.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "hal/SdoClient.hpp"

namespace {

using namespace std::chrono_literals;
using nurbsd::daemon::ExecutorSnapshot;
using nurbsd::daemon::MotionJobExecutor;
using nurbsd::daemon::ProgramText;

constexpr std::uint8_t spindle_node = 5, io_node = 6;
constexpr std::uint8_t flood_bit = 1 << 1;  // gantry-xyz.toml [io].flood = 1
constexpr int first_cut_line = 9;

// Line numbers matter: the stops and the first cut are asserted at theirs.
const char* const job =
    "(tool change, spindle, coolant, a program stop)\n"  // 1
    "G21 G90 G17 G54 G64\n"                              // 2
    "T2 M6\n"                                            // 3
    "G43 H2\n"                                           // 4
    "S12000 M3\n"                                        // 5
    "G0 X10 Y10 Z-20\n"                                  // 6
    "M8\n"                                               // 7
    "F1200\n"                                            // 8
    "G1 Z-30\n"                                          // 9: the first cut
    "G1 X40\n"                                           // 10
    "M0\n"                                               // 11
    "G1 Y30\n"                                           // 12
    "G1 X10\n"                                           // 13
    "G0 Z-20\n"                                          // 14
    "M5 M9 M30\n";                                       // 15

ProgramText program(std::string name, std::string text) { return {std::move(name), {}, std::move(text)}; }

class MachineCodesJob : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    executor_ = new MotionJobExecutor(NURBSD_GANTRY_TOML, nurbsd::daemon::BusSpec::parse("sim"));
    peer_bus_ = executor_->simulated_drives()->attach();
    peer_ = new nurbsd::hal::SdoClient(*peer_bus_, 1000ms);
  }
  static void TearDownTestSuite() {
    delete peer_;
    peer_bus_.reset();
    delete executor_;
  }
  void SetUp() override {
    ExecutorSnapshot s = poll();
    if (!s.fault.empty()) ASSERT_TRUE(executor_->reset().ok);
  }

  static ExecutorSnapshot poll() {
    ExecutorSnapshot s;
    executor_->poll(s);
    return s;
  }
  template <typename F>
  static ExecutorSnapshot poll_until(F done, std::chrono::milliseconds timeout = 30s) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    ExecutorSnapshot s;
    do {
      executor_->poll(s);
      if (done(s)) return s;
      std::this_thread::sleep_for(2ms);
    } while (std::chrono::steady_clock::now() < until);
    ADD_FAILURE() << "condition not met within " << timeout.count() << " ms (stop '" << s.stop << "', line "
                  << s.line << ", fault '" << s.fault << "')";
    return s;
  }
  // The job stands: the joints it commands do not change over `window`.
  static void expect_standing(std::chrono::milliseconds window) {
    const ExecutorSnapshot first = poll();
    const auto until = std::chrono::steady_clock::now() + window;
    while (std::chrono::steady_clock::now() < until) {
      const ExecutorSnapshot s = poll();
      ASSERT_EQ(s.joints, first.joints) << "a setpoint moved while the job stood at '" << first.stop << "'";
      ASSERT_EQ(s.feed_mm_s, 0.0);
      std::this_thread::sleep_for(5ms);
    }
  }
  static std::int32_t target_velocity() { return peer_->upload_value<std::int32_t>(spindle_node, 0x60FF, 0); }
  static std::int32_t velocity_actual() { return peer_->upload_value<std::int32_t>(spindle_node, 0x606C, 0); }
  static std::uint8_t outputs() { return peer_->upload_value<std::uint8_t>(io_node, 0x6200, 1); }

  static MotionJobExecutor* executor_;
  static std::shared_ptr<nurbsd::hal::CanBus> peer_bus_;
  static nurbsd::hal::SdoClient* peer_;
};

MotionJobExecutor* MachineCodesJob::executor_ = nullptr;
std::shared_ptr<nurbsd::hal::CanBus> MachineCodesJob::peer_bus_;
nurbsd::hal::SdoClient* MachineCodesJob::peer_ = nullptr;

TEST_F(MachineCodesJob, StopsAtM6AndM0SpinsUpBeforeTheCutAndSwitchesCoolant) {
  ASSERT_TRUE(executor_->load(program("mcodes.ngc", job)).ok);
  ASSERT_TRUE(executor_->start().ok);

  // M6: standing, the spindle off, until resumed.
  auto s = poll_until([](const ExecutorSnapshot& x) { return x.stop_needs_resume || !x.fault.empty(); });
  ASSERT_TRUE(s.fault.empty()) << s.fault;
  EXPECT_EQ(s.stop, "change to tool 2 (M6 at line 3)");
  expect_standing(300ms);
  EXPECT_EQ(target_velocity(), 0);
  EXPECT_EQ(poll().tool, 0);  // in the spindle once the operator is done
  ASSERT_TRUE(executor_->resume().ok);
  EXPECT_EQ(poll().tool, 2);

  // Up to the first cut: the spindle is commanded 12000 rpm, and the cut waits for the drive to get there.
  bool reached_before_cut = false;
  double actual_at_cut = 0.0;
  s = poll_until([&](const ExecutorSnapshot& x) {
    const bool cutting = x.line == first_cut_line && x.feed_mm_s > 0.0;
    if (cutting) {
      reached_before_cut = target_velocity() == 12000;
      actual_at_cut = velocity_actual();
    }
    return cutting || !x.fault.empty();
  });
  ASSERT_TRUE(s.fault.empty()) << s.fault;
  EXPECT_TRUE(reached_before_cut) << "the spindle's target velocity was not 12000 when the first cut moved";
  EXPECT_NEAR(actual_at_cut, 12000.0, 0.02 * 12000.0) << "the cut moved before the spindle reported its speed";
  EXPECT_TRUE(s.spindle_at_speed);
  EXPECT_EQ(s.spindle_direction, "cw");
  EXPECT_EQ(outputs() & flood_bit, flood_bit);
  EXPECT_TRUE(s.flood);

  // M0: standing with the spindle and coolant on, until resumed.
  s = poll_until([](const ExecutorSnapshot& x) { return x.stop_needs_resume || !x.fault.empty(); });
  ASSERT_TRUE(s.fault.empty()) << s.fault;
  EXPECT_EQ(s.stop, "M0 at line 11");
  expect_standing(300ms);
  EXPECT_EQ(target_velocity(), 12000);
  ASSERT_TRUE(executor_->resume().ok);

  s = poll_until([](const ExecutorSnapshot& x) { return x.finished || !x.fault.empty(); });
  ASSERT_TRUE(s.fault.empty()) << s.fault;
  EXPECT_NEAR(s.position[0], 10.0, 1e-6);
  EXPECT_NEAR(s.position[2], -20.0, 1e-6);
  std::this_thread::sleep_for(50ms);
  EXPECT_EQ(target_velocity(), 0);  // M5
  EXPECT_EQ(outputs() & flood_bit, 0);  // M9
  const auto stopped = std::chrono::steady_clock::now() + 10s;
  while (velocity_actual() != 0 && std::chrono::steady_clock::now() < stopped) std::this_thread::sleep_for(20ms);
  EXPECT_EQ(velocity_actual(), 0);
}

TEST_F(MachineCodesJob, AbortStopsTheSpindle) {
  ASSERT_TRUE(executor_->load(program("mcodes.ngc", job)).ok);
  ASSERT_TRUE(executor_->start().ok);
  poll_until([](const ExecutorSnapshot& x) { return x.stop_needs_resume; });
  ASSERT_TRUE(executor_->resume().ok);
  poll_until([](const ExecutorSnapshot& x) { return x.line == first_cut_line && x.feed_mm_s > 0.0; });
  ASSERT_EQ(target_velocity(), 12000);
  ASSERT_TRUE(executor_->abort().ok);
  std::this_thread::sleep_for(100ms);
  EXPECT_EQ(target_velocity(), 0);
  EXPECT_EQ(outputs() & flood_bit, 0);
  const auto s = poll_until([](const ExecutorSnapshot& x) { return x.spindle_actual_rpm == 0.0; }, 10s);
  EXPECT_EQ(s.spindle_commanded_rpm, 0.0);
}

TEST_F(MachineCodesJob, BadProgramsAreRefusedAtLoad) {
  const auto refused = [](const char* text) { return executor_->load(program("bad.ngc", text)).message; };
  EXPECT_EQ(refused("G21\nS30000 M3\n"),
            "bad.ngc:2:1: error: S30000 is above the spindle's maximum of 24000 rpm ([spindle].max_rpm)");
  EXPECT_EQ(refused("T9 M6\n"), "bad.ngc:1:4: error: M6: tool 9 is not in the machine file's tool table");
  EXPECT_TRUE(refused("G0 X1\nG96 S200 M3\n").starts_with("bad.ngc:2:1: error: G96 (constant surface speed) is not supported"));
}

}  // namespace
