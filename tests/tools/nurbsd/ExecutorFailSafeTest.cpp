// The motion pipeline's fail-safe in-process (gantry-xyz, simulated drives on the loopback bus, the
// real-time loop): drives disabled at start-up, each planner failure (test hook) and a drive leaving
// Operation enabled by itself ending in fault with every drive stopped, nothing enabled again by reset.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <memory>
#include <regex>
#include <thread>

#include "tests/tools/nurbsd/ExecutorOnSimulatedDrives.hpp"
#include "tools/nurbsd/MotionJobExecutor.hpp"
#include "tools/nurbsd-sim/SimulatedDrives.hpp"

namespace {

using namespace std::chrono_literals;
using nurbsd::daemon::ExecutorSnapshot;
using nurbsd::daemon::MotionJobExecutor;
using nurbsd::daemon::SimulatedDrives;

// 60 mm along X at 50 mm/s: about 1.3 s of motion.
const char* const line = "G21 G90 G54 G64\nG1 X0 Y0 F3000\nG1 X60 Y0\nM2\n";

struct FailSafe : ::testing::Test {
  std::shared_ptr<SimulatedDrives> drives;  // nurbsd-sim's, kept so that a test can attach a peer
  std::unique_ptr<MotionJobExecutor> executor;

  void make(const char* hook) {
    if (hook) {
      setenv("NURBSD_TEST_PLANNER_FAULT", hook, 1);
    } else {
      unsetenv("NURBSD_TEST_PLANNER_FAULT");
    }
    const auto machine =
        std::make_shared<const nurbsd::machine::MachineFile>(nurbsd::machine::load_machine_file(NURBSD_GANTRY_TOML));
    const auto open = [this](const nurbsd::machine::MachineFile& m, const nurbsd::daemon::BusSpec&) {
      drives = std::make_shared<SimulatedDrives>(*m.bus, nurbsd::daemon::power_on_joints(m));
      return nurbsd::daemon::DriveBus{drives->master_end(), drives};
    };
    executor = std::make_unique<MotionJobExecutor>(machine, nurbsd::daemon::BusSpec::parse("sim"), open);
    unsetenv("NURBSD_TEST_PLANNER_FAULT");
  }
  template <typename F>
  ExecutorSnapshot poll_until(F done, std::chrono::milliseconds timeout = 10s) {
    return nurbsd::daemon::test::poll_until(*executor, done, timeout);
  }
  static std::int64_t fault_cycle(const std::string& fault) {
    std::smatch m;
    return std::regex_search(fault, m, std::regex("in cycle ([0-9]+)")) ? std::stoll(m[1]) : -1;
  }
  // The fault stops every drive, start is refused, reset enables nothing.
  void expect_latched_and_stopped() {
    std::this_thread::sleep_for(300ms);
    EXPECT_FALSE(executor->drives_enabled());
    EXPECT_FALSE(executor->start().ok);
    ASSERT_TRUE(executor->reset().ok);
    std::this_thread::sleep_for(100ms);
    EXPECT_FALSE(executor->drives_enabled()) << "reset enables nothing";
  }
};

TEST_F(FailSafe, DrivesComeUpDisabledAndStartEnablesThem) {
  make(nullptr);
  std::this_thread::sleep_for(200ms);
  EXPECT_FALSE(executor->drives_enabled());
  ASSERT_TRUE(executor->enable().ok);
  EXPECT_TRUE(executor->drives_enabled());
  ASSERT_TRUE(executor->disable().ok);
  std::this_thread::sleep_for(50ms);
  EXPECT_FALSE(executor->drives_enabled());
  ASSERT_TRUE(executor->load({"line.ngc", {}, line}).ok);
  ASSERT_TRUE(executor->start().ok);
  EXPECT_TRUE(executor->drives_enabled());
  const auto s = poll_until([](const ExecutorSnapshot& x) { return x.finished || !x.fault.empty(); });
  EXPECT_TRUE(s.fault.empty()) << s.fault;
}

TEST_F(FailSafe, PlannerExceptionFaultsAtOnce) {
  make("throw@0.5");
  ASSERT_TRUE(executor->load({"line.ngc", {}, line}).ok);
  ASSERT_TRUE(executor->start().ok);
  const auto s = poll_until([](const ExecutorSnapshot& x) { return !x.fault.empty(); });
  EXPECT_NE(s.fault.find("job: planner failed in cycle"), std::string::npos) << s.fault;
  EXPECT_NE(s.fault.find(": injected planner failure at t = 0.5"), std::string::npos) << s.fault;
  EXPECT_NE(s.fault.find("every drive quick-stopped"), std::string::npos) << s.fault;
  expect_latched_and_stopped();
}

TEST_F(FailSafe, HungPlannerIsCaughtWithinItsDeadline) {
  make("hang@0.5");
  ASSERT_TRUE(executor->load({"line.ngc", {}, line}).ok);
  ASSERT_TRUE(executor->start().ok);
  const auto s = poll_until([](const ExecutorSnapshot& x) { return !x.fault.empty(); });
  const bool caught = s.fault.find("planner missed its deadline") != std::string::npos ||
                      s.fault.find("setpoint queue starved") != std::string::npos;
  EXPECT_TRUE(caught) << s.fault;
  std::cout << "measured: hung planner: " << s.fault << "\n";
  expect_latched_and_stopped();
}

TEST_F(FailSafe, UnreachableSetpointFaultsInTheLoop) {
  make("unreachable@0.5");
  ASSERT_TRUE(executor->load({"line.ngc", {}, line}).ok);
  ASSERT_TRUE(executor->start().ok);
  const auto s = poll_until([](const ExecutorSnapshot& x) { return !x.fault.empty(); });
  EXPECT_NE(s.fault.find("inverse kinematics failed"), std::string::npos) << s.fault;
  EXPECT_NE(s.fault.find("cannot reach"), std::string::npos) << s.fault;
  expect_latched_and_stopped();
}

TEST_F(FailSafe, ADriveThatQuickStopsByItselfStopsTheOthersAlongThePath) {
  make(nullptr);
  ASSERT_TRUE(executor->load({"line.ngc", {}, "G21 G90 G54 G64\nG1 X0 Y0 F3000\nG1 X60 Y30\nM2\n"}).ok);
  ASSERT_TRUE(executor->start().ok);
  poll_until([](const ExecutorSnapshot& x) { return x.progress > 0.3; });
  auto peer = drives->attach();
  nurbsd::hal::CanFrame sdo;
  sdo.id = 0x600 + 4;  // Z, alone on its joint
  sdo.dlc = 8;
  sdo.data = {0x2F, 0x04, 0x20, 0x00, 0x01, 0x00, 0x00, 0x00};  // 0x2004 = 1: quick stop by itself
  const auto injected = std::int64_t(executor->loop_stats().cycles);
  ASSERT_TRUE(peer->send(sdo));
  const auto s = poll_until([](const ExecutorSnapshot& x) { return !x.fault.empty(); }, 5s);
  EXPECT_NE(s.fault.find("node 4: left Operation enabled"), std::string::npos) << s.fault;
  EXPECT_NE(s.fault.find("along the path"), std::string::npos) << s.fault;
  const std::int64_t detected = fault_cycle(s.fault);
  std::cout << "measured: drive-side quick stop detected " << detected - injected << " cycles (1 kHz) after the SDO write\n";
  EXPECT_LE(detected - injected, 100) << "the SDO write, the drive, its next TPDO: a few cycles on an idle host";
  // The path stop brings X and Y to rest on the line, then every drive is quick-stopped.
  poll_until([this](const ExecutorSnapshot&) { return !executor->drives_enabled(); }, 3s);
  expect_latched_and_stopped();
}

}  // namespace
