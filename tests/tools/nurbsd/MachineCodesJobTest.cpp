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
#include "tests/tools/nurbsd/ExecutorOnSimulatedDrives.hpp"
#include "tests/tools/MachineCodesProgram.hpp"

namespace {

using namespace std::chrono_literals;
using nurbsd::daemon::ExecutorSnapshot;
using nurbsd::daemon::MotionJobExecutor;
using nurbsd::daemon::ProgramText;

constexpr std::uint8_t spindle_node = 5, io_node = 6;
constexpr std::uint8_t flood_bit = 1 << 1;  // gantry-xyz.toml [io].flood = 1
constexpr int first_cut_line = nurbsd::test::machine_codes_first_cut_line;
const char* const job = nurbsd::test::machine_codes_program;

ProgramText program(std::string name, std::string text) { return {std::move(name), {}, std::move(text)}; }

class MachineCodesJob : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    executor_ = nurbsd::daemon::test::executor_on_simulated_drives(NURBSD_GANTRY_TOML, drives_).release();
    peer_bus_ = drives_->attach();
    peer_ = new nurbsd::hal::SdoClient(*peer_bus_, 1000ms);
  }
  static void TearDownTestSuite() {
    delete peer_;
    peer_bus_.reset();
    delete executor_;
    drives_.reset();
  }
  void SetUp() override {
    ExecutorSnapshot s = poll();
    if (!s.fault.empty()) ASSERT_TRUE(executor_->reset().ok);
  }

  static ExecutorSnapshot poll() { return nurbsd::daemon::test::poll(*executor_); }
  template <typename F>
  static ExecutorSnapshot poll_until(F done, std::chrono::milliseconds timeout = 30s) {
    return nurbsd::daemon::test::poll_until(*executor_, done, timeout);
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
  // Standing at M0 with the spindle and coolant on, as the operator's verbs find it.
  static void stand_at_m0() {
    ASSERT_TRUE(executor_->load(program("mcodes.ngc", job)).ok);
    ASSERT_TRUE(executor_->start().ok);
    for (const char* stop : {"change to tool 2 (M6 at line 3)", "M0 at line 11"}) {
      const ExecutorSnapshot s =
          poll_until([&](const ExecutorSnapshot& x) { return (x.stop_needs_resume && x.stop == stop) || !x.fault.empty(); });
      ASSERT_TRUE(s.fault.empty() && s.stop == stop) << s.fault << " / " << s.stop;
      if (std::string(stop).starts_with("change")) ASSERT_TRUE(executor_->resume().ok);
    }
  }
  static std::int32_t target_velocity() { return peer_->upload_value<std::int32_t>(spindle_node, 0x60FF, 0); }
  static std::int32_t velocity_actual() { return peer_->upload_value<std::int32_t>(spindle_node, 0x606C, 0); }
  static std::uint8_t outputs() { return peer_->upload_value<std::uint8_t>(io_node, 0x6200, 1); }

  static MotionJobExecutor* executor_;
  static std::shared_ptr<nurbsd::daemon::SimulatedDrives> drives_;
  static std::shared_ptr<nurbsd::hal::CanBus> peer_bus_;
  static nurbsd::hal::SdoClient* peer_;
};

MotionJobExecutor* MachineCodesJob::executor_ = nullptr;
std::shared_ptr<nurbsd::daemon::SimulatedDrives> MachineCodesJob::drives_;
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

// The e-stop at a program stop is the e-stop from anywhere: latched, the spindle commanded to 0 and
// every output off in the next cycles, nothing goes on with resume, only reset clears it.
TEST_F(MachineCodesJob, EStopWhileStandingAtM0LatchesAndStopsTheSpindle) {
  stand_at_m0();
  ASSERT_EQ(target_velocity(), 12000);
  ASSERT_EQ(outputs() & flood_bit, flood_bit);
  ASSERT_TRUE(executor_->emergency_stop().ok);
  std::this_thread::sleep_for(100ms);
  const ExecutorSnapshot s = poll();
  EXPECT_EQ(s.fault, "e-stop");
  EXPECT_EQ(target_velocity(), 0);
  EXPECT_EQ(outputs(), 0);
  EXPECT_FALSE(executor_->resume().ok);
  ASSERT_TRUE(executor_->reset().ok);
}

// Abort at a program stop ends the job there: the spindle and coolant go off, nothing moves.
TEST_F(MachineCodesJob, AbortWhileStandingAtM0EndsTheJob) {
  stand_at_m0();
  const ExecutorSnapshot before = poll();
  ASSERT_TRUE(executor_->abort().ok);
  std::this_thread::sleep_for(100ms);
  EXPECT_EQ(target_velocity(), 0);
  EXPECT_EQ(outputs() & flood_bit, 0);
  const ExecutorSnapshot s = poll_until([](const ExecutorSnapshot& x) { return x.finished || !x.fault.empty(); }, 10s);
  EXPECT_TRUE(s.fault.empty()) << s.fault;
  EXPECT_EQ(s.joints, before.joints) << "the abort at a stop moved the machine";
  EXPECT_TRUE(s.stop.empty()) << s.stop;
}

// MDI is a job of its own whose end switches the spindle off and which has no pause to resume a stop
// from: machine codes are refused with the reason, before anything moves.
TEST_F(MachineCodesJob, MdiRefusesMachineCodesWithTheReason) {
  for (const char* lines : {"M3 S1000", "S1000", "M8", "T2 M6", "M0", "M64 P0"}) {
    const auto r = executor_->mdi(lines);
    EXPECT_FALSE(r.ok) << lines;
    EXPECT_NE(r.message.find("are not run by MDI: put them in a program"), std::string::npos) << lines << ": " << r.message;
  }
  EXPECT_EQ(target_velocity(), 0);
}

// Run from a line does not run the lines before on the machine: after M3 it is refused, since the
// spindle would not be turning for the cut.
TEST_F(MachineCodesJob, RunFromALineAfterTheSpindleStartsIsRefused) {
  ASSERT_TRUE(executor_->load(program("mcodes.ngc", job)).ok);
  for (int line : {first_cut_line, 12}) {
    const auto r = executor_->start_at(line, true);
    EXPECT_FALSE(r.ok) << line;
    EXPECT_NE(r.message.find("leave the spindle on, which a run from a line does not restore"), std::string::npos)
        << line << ": " << r.message;
  }
}

TEST_F(MachineCodesJob, BadProgramsAreRefusedAtLoad) {
  const auto refused = [](const char* text) { return executor_->load(program("bad.ngc", text)).message; };
  EXPECT_EQ(refused("G21\nS30000 M3\n"),
            "bad.ngc:2:1: error: S30000 is above the spindle's maximum of 24000 rpm ([spindle].max_rpm)");
  EXPECT_EQ(refused("T9 M6\n"), "bad.ngc:1:4: error: M6: tool 9 is not in the machine's tool table");
  EXPECT_TRUE(refused("G0 X1\nG96 S200 M3\n").starts_with("bad.ngc:2:1: error: G96 (constant surface speed) is not supported"));
}

}  // namespace
