// MotionJobExecutor in-process: the gantry machine file, simulated drives on the loopback bus, the
// real-time loop and the planning thread, as `nurbsd-sim --bus sim` runs them.
#include "tests/tools/nurbsd/ExecutorOnSimulatedDrives.hpp"
#include "tools/nurbsd/MotionJobExecutor.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "tools/nurbsd-sim/SimulatedDrives.hpp"

namespace {

using namespace std::chrono_literals;
using nurbsd::daemon::ExecutorSnapshot;
using nurbsd::daemon::MotionJobExecutor;
using nurbsd::daemon::ProgramText;
using nurbsd::daemon::SimulatedDrives;

// The gantry's G54 = (300, 300, -75) mm; Y2 = 600 - Y and Z = -z (sign -1 in the machine file).
std::array<double, 4> gantry_joints(double x, double y, double z) {
  return {300 + x, 300 + y, 600 - (300 + y), 75 - z};
}

ProgramText program(std::string name, std::string text) { return {std::move(name), {}, std::move(text)}; }

class MotionExecutor : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const auto machine =
        std::make_shared<const nurbsd::machine::MachineFile>(nurbsd::machine::load_machine_file(NURBSD_GANTRY_TOML));
    // nurbsd-sim's bus, keeping hold of the drives so that a test can attach a peer to their bus.
    const auto open = [](const nurbsd::machine::MachineFile& m, const nurbsd::daemon::BusSpec&) {
      drives_ = std::make_shared<SimulatedDrives>(*m.bus, nurbsd::daemon::power_on_joints(m));
      return nurbsd::daemon::DriveBus{drives_->master_end(), drives_};
    };
    executor_ = new MotionJobExecutor(machine, nurbsd::daemon::BusSpec::parse("sim"), open);
  }
  static void TearDownTestSuite() {
    delete executor_;
    executor_ = nullptr;
    drives_.reset();
  }
  void SetUp() override {
    // Each test starts from a clean, enabled machine, wherever the last one left it.
    ExecutorSnapshot s = poll();
    if (!s.fault.empty()) ASSERT_TRUE(executor_->reset().ok);
  }

  static ExecutorSnapshot poll() { return nurbsd::daemon::test::poll(*executor_); }
  template <typename F>
  static ExecutorSnapshot poll_until(F done, std::chrono::milliseconds timeout = 20s) {
    return nurbsd::daemon::test::poll_until(*executor_, done, timeout);
  }
  static void expect_joints(const ExecutorSnapshot& s, std::array<double, 4> expected, double tol) {
    ASSERT_EQ(s.joints.size(), 4u);
    for (std::size_t j = 0; j < 4; ++j) EXPECT_NEAR(s.joints[j], expected[j], tol) << "joint " << j;
  }

  static MotionJobExecutor* executor_;
  static std::shared_ptr<SimulatedDrives> drives_;
};

MotionJobExecutor* MotionExecutor::executor_ = nullptr;
std::shared_ptr<SimulatedDrives> MotionExecutor::drives_;

const char* const square = "G21 G90 G17 G54 G64\nG1 X20 Y0 F3000\nG3 X40 Y20 I0 J20\nG1 Y40\nG1 X20\nM2\n";

TEST_F(MotionExecutor, RunsAProgramToItsEndWhereTheDrivesStand) {
  ASSERT_TRUE(executor_->load(program("square.ngc", square)).ok);
  ASSERT_TRUE(executor_->start().ok);
  const auto s = poll_until([](const ExecutorSnapshot& x) { return x.finished || !x.fault.empty(); });
  ASSERT_TRUE(s.fault.empty()) << s.fault;
  EXPECT_DOUBLE_EQ(s.progress, 1.0);
  EXPECT_EQ(s.line, 5);
  EXPECT_NEAR(s.position[0], 20.0, 1e-6);
  EXPECT_NEAR(s.position[1], 40.0, 1e-6);
  EXPECT_NEAR(s.position[2], 0.0, 1e-6);
  // The joints commanded at the end, against the gantry's closed-form inverse.
  expect_joints(s, gantry_joints(20, 40, 0), 1e-6);
  EXPECT_GT(s.cycles, 1000u);
  EXPECT_EQ(executor_->starved_cycles(), 0u);
}

TEST_F(MotionExecutor, RefusesABadProgramAtItsSourceAndDoesNotMove) {
  const auto before = poll();
  const auto r = executor_->load(program("bad.ngc", "G21 G90 G54\nG1 X10 F600\nG1 X20 Q\n"));
  ASSERT_FALSE(r.ok);
  EXPECT_TRUE(r.message.starts_with("bad.ngc:3:")) << r.message;
  // Beyond the X travel (program X 320 = machine 620 > 600): refused at its line, naming the axis
  // at the first limit its setpoints pass, the soft limit 590 mm inside that travel.
  const auto far = executor_->load(program("far.ngc", "G21 G90 G54\nG1 X10 F3000\nG1 X320\n"));
  ASSERT_FALSE(far.ok);
  EXPECT_TRUE(far.message.starts_with("far.ngc:3:1: axis X at ")) << far.message;
  EXPECT_NE(far.message.find("beyond its soft limit 590.000 mm"), std::string::npos) << far.message;
  std::this_thread::sleep_for(50ms);
  const auto after = poll();
  for (std::size_t j = 0; j < before.joints.size(); ++j) EXPECT_EQ(after.joints[j], before.joints[j]);
}

TEST_F(MotionExecutor, FeedHoldStopsOnThePathAndResumeFinishes) {
  const char* line = "G21 G90 G54 G64\nG1 X0 Y0 F3000\nG1 X60 Y0\nG1 X0 Y0\nM2\n";
  ASSERT_TRUE(executor_->load(program("line.ngc", line)).ok);
  ASSERT_TRUE(executor_->start().ok);
  poll_until([](const ExecutorSnapshot& x) { return x.line == 3 && x.position[0] > 10.0; });
  ASSERT_TRUE(executor_->pause().ok);
  const auto held = poll_until([](const ExecutorSnapshot& x) { return x.feed_mm_s == 0.0; }, 2s);
  std::this_thread::sleep_for(200ms);
  const auto still = poll();
  EXPECT_EQ(still.position, held.position);
  EXPECT_LT(still.progress, 0.9);
  EXPECT_FALSE(still.finished);
  // On the line Y = 0 of the program, stopped short of its end.
  EXPECT_NEAR(still.position[1], 0.0, 1e-9);
  EXPECT_GT(still.position[0], 10.0);
  EXPECT_LT(still.position[0], 60.0);
  ASSERT_TRUE(executor_->resume().ok);
  const auto s = poll_until([](const ExecutorSnapshot& x) { return x.finished || !x.fault.empty(); });
  EXPECT_TRUE(s.fault.empty()) << s.fault;
  EXPECT_NEAR(s.position[0], 0.0, 1e-6);
}

TEST_F(MotionExecutor, AbortStopsOnThePathShortOfTheEnd) {
  const char* line = "G21 G90 G54 G64\nG1 X0 Y0 F3000\nG1 X0 Y80\nM2\n";
  ASSERT_TRUE(executor_->load(program("abort.ngc", line)).ok);
  ASSERT_TRUE(executor_->start().ok);
  poll_until([](const ExecutorSnapshot& x) { return x.progress > 0.3; });
  ASSERT_TRUE(executor_->set_feed_override(0.5).ok);
  ASSERT_TRUE(executor_->abort().ok);
  const auto s = poll_until([](const ExecutorSnapshot& x) { return x.finished || !x.fault.empty(); });
  EXPECT_TRUE(s.fault.empty()) << s.fault;
  EXPECT_LT(s.progress, 0.95);
  EXPECT_NEAR(s.position[0], 0.0, 1e-9);
  EXPECT_GT(s.position[1], 20.0);
  EXPECT_LT(s.position[1], 78.0);
  ASSERT_TRUE(executor_->set_feed_override(1.0).ok);
}

TEST_F(MotionExecutor, ADriveFaultMidJobEndsInFaultWithTheErrorAndResetRecovers) {
  const char* line = "G21 G90 G54 G64\nG1 X0 Y0 F3000\nG1 X-60 Y0\nM2\n";
  ASSERT_TRUE(executor_->load(program("fault.ngc", line)).ok);
  ASSERT_TRUE(executor_->start().ok);
  poll_until([](const ExecutorSnapshot& x) { return x.progress > 0.3; });
  // An independent node writes the drive's fault-injection object 0x2002 (EMCY code) over SDO.
  auto peer = drives_->attach();
  nurbsd::hal::CanFrame sdo;
  sdo.id = 0x600 + 2;
  sdo.dlc = 8;
  sdo.data = {0x2B, 0x02, 0x20, 0x00, 0x11, 0x86, 0x00, 0x00};  // download 2 bytes: 0x8611
  ASSERT_TRUE(peer->send(sdo));
  const auto s = poll_until([](const ExecutorSnapshot& x) { return !x.fault.empty(); }, 5s);
  EXPECT_NE(s.fault.find("node 2"), std::string::npos) << s.fault;
  EXPECT_NE(s.fault.find("0x8611"), std::string::npos) << s.fault;
  EXPECT_FALSE(executor_->start().ok);
  const nurbsd::daemon::ExecutorResult reset = executor_->reset();
  ASSERT_TRUE(reset.ok) << reset.message;
  EXPECT_TRUE(poll().fault.empty());
}

}  // namespace
