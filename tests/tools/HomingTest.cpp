// The master's homing (hal/Cia402Homing) against the simulated drives (tools/nurbs-drive-sim) on the
// loopback bus, with the real-time loop running the CANopen master: each of the simulator's methods,
// the statusword's homing bits as python-canopen's BaseNode402 reads them, and the failures.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <thread>

#include "hal/Cia402Homing.hpp"
#include "hal/DriveStartup.hpp"
#include "hal/LoopbackCanBus.hpp"
#include "hal/RealtimeLoop.hpp"
#include "tools/nurbs-drive-sim/DriveSimulator.hpp"

namespace nurbsd::hal {
namespace {

// python-canopen's Homing.STATES (mask 0x3400), the independent reading of the same table.
TEST(HomingStatus, ReadsTheBitsAsCanopenDoes) {
  EXPECT_EQ(homing_status(0x0000 | 0x0237), HomingStatus::in_progress);
  EXPECT_EQ(homing_status(0x0400 | 0x0237), HomingStatus::interrupted);
  EXPECT_EQ(homing_status(0x1000 | 0x0237), HomingStatus::attained);
  EXPECT_EQ(homing_status(0x1400 | 0x0237), HomingStatus::completed);
  EXPECT_EQ(homing_status(0x2000 | 0x0237), HomingStatus::error_moving);
  EXPECT_EQ(homing_status(0x2400 | 0x0237), HomingStatus::error_stopped);
}

struct Hold final : CycleCallback {
  void update(const CycleContext&, JointIo&) noexcept override {}
};

BusConfig two_drives() {
  BusConfig c;
  c.cycle_hz = 500;
  c.following_error_window = 2000;
  c.joints = {"A", "B"};
  for (std::uint8_t n = 1; n <= 2; ++n) {
    DriveMapping m;
    m.node = n;
    m.joint = c.joints[n - 1];
    m.joint_index = n - 1;
    m.counts_per_unit = 1000;
    c.drives.push_back(m);
  }
  return c;
}

// Simulated drives served by their own thread, the master in a real-time loop, drives enabled.
class HomingBench {
 public:
  explicit HomingBench(std::vector<drive_sim::DriveSettings> drives)
      : segment_(LoopbackSegment::create()), drives_end_(segment_->attach()), master_end_(segment_->attach()),
        simulator_(*drives_end_, drives, nullptr) {
    simulator_.power_on(drive_sim::DriveSimulator::monotonic_ns());
    thread_ = std::jthread([this](std::stop_token stop) { simulator_.run(stop); });
    const BroughtUp up = bring_up_drives(*master_end_, config_);
    config_ = up.config;
    master_ = std::make_unique<CanOpenMaster>(*master_end_, config_);
    master_->seed_heartbeats(up.heartbeats);
    loop_ = std::make_unique<RealtimeLoop>(*master_, hold_, RealtimeLoop::Options{.hz = config_.cycle_hz});
    loop_->start();
    master_->request_enable();
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (!master_->enabled() && std::chrono::steady_clock::now() < until)
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ~HomingBench() { stop(); }
  void stop() {
    loop_->stop();
    thread_.request_stop();
    if (thread_.joinable()) thread_.join();
  }
  CanOpenMaster& master() { return *master_; }
  const BusConfig& config() const { return config_; }
  drive_sim::SimulatedDrive& drive(std::size_t i) { return simulator_.drive(i); }
  // Cycles pass with the loop holding the drives.
  void settle(int ms) { std::this_thread::sleep_for(std::chrono::milliseconds(ms)); }

 private:
  std::shared_ptr<LoopbackSegment> segment_;
  std::shared_ptr<CanBus> drives_end_, master_end_;
  drive_sim::DriveSimulator simulator_;
  std::jthread thread_;
  BusConfig config_ = two_drives();
  std::unique_ptr<CanOpenMaster> master_;
  Hold hold_;
  std::unique_ptr<RealtimeLoop> loop_;
};

drive_sim::DriveSettings at(std::uint8_t node, std::int32_t counts) {
  drive_sim::DriveSettings s;
  s.node_id = node;
  s.initial_position = counts;
  return s;
}

TEST(Cia402Homing, CurrentPositionBecomesTheHomeOffset) {
  for (std::int8_t method : {std::int8_t(35), std::int8_t(37)}) {
    HomingBench bench({at(1, 123'456), at(2, -5'000)});
    ASSERT_TRUE(bench.master().enabled());
    Cia402Homing homing(bench.master(), bench.config());
    homing.home({{0, method, 0, 0, 0, 10'000}});
    bench.settle(50);
    EXPECT_FALSE(bench.master().has_fault()) << describe(bench.master().fault());
    // Stop first: the drives' state is read from this thread afterwards.
    bench.stop();
    EXPECT_EQ(bench.drive(0).dictionary().get(0x6064, 0), 10'000) << "method " << int(method);
    EXPECT_EQ(bench.drive(0).dictionary().get(0x6061, 0), 8) << "back in CSP";
    EXPECT_NEAR(bench.drive(0).motor_position(), 123'456, 1) << "method " << int(method) << " moves nothing";
    EXPECT_EQ(bench.drive(1).dictionary().get(0x6064, 0), -5'000) << "the other drive is not homed";
  }
}

// Methods 17 and 18: the drive runs to the switch, backs off to its edge, and the edge reads the
// home offset; it stands beyond the edge by the braking distance from the zero speed, at most.
TEST(Cia402Homing, LimitSwitchEdgeBecomesTheHomeOffset) {
  struct Case {
    std::int8_t method;
    std::int32_t start, switch_at;
  };
  for (const Case c : {Case{17, 40'000, 10'000}, Case{18, -20'000, 30'000}, Case{17, 5'000, 10'000}}) {
    drive_sim::DriveSettings s = at(1, c.start);
    (c.method == 17 ? s.negative_limit_switch : s.positive_limit_switch) = c.switch_at;
    HomingBench bench({s, at(2, 0)});
    ASSERT_TRUE(bench.master().enabled());
    Cia402Homing homing(bench.master(), bench.config());
    const std::int32_t home = -777;
    const std::uint32_t zero_speed = 2'000, accel = 1'000'000;
    homing.home({{0, c.method, 50'000, zero_speed, accel, home}});
    bench.settle(50);
    EXPECT_FALSE(bench.master().has_fault()) << describe(bench.master().fault());
    bench.stop();
    const double motor = bench.drive(0).motor_position();
    const double reported = double(bench.drive(0).dictionary().get(0x6064, 0));
    // The coordinate: the switch's edge reads `home`, exactly (to the count of rounding).
    EXPECT_NEAR(reported - home, motor - c.switch_at, 1.0) << "method " << int(c.method) << " from " << c.start;
    // Off the switch, on the side away from it, within the braking distance of the zero speed (+ loop lag).
    const double beyond = (motor - c.switch_at) * (c.method == 17 ? 1 : -1);
    const double braking = double(zero_speed) * zero_speed / (2.0 * accel);
    EXPECT_GT(beyond, 0.0);
    EXPECT_LT(beyond, braking + 0.05 * zero_speed);
    EXPECT_EQ(bench.drive(0).dictionary().get(0x6061, 0), 8);
  }
}

// Both drives of one step home together (a gantry's two Y motors).
TEST(Cia402Homing, OneStepHomesItsDrivesTogether) {
  drive_sim::DriveSettings a = at(1, 20'000), b = at(2, 580'000);
  a.negative_limit_switch = 0;
  b.positive_limit_switch = 600'000;
  HomingBench bench({a, b});
  Cia402Homing homing(bench.master(), bench.config());
  const auto t0 = std::chrono::steady_clock::now();
  homing.home({{0, 17, 40'000, 2'000, 400'000, 10'000}, {1, 18, 40'000, 2'000, 400'000, 590'000}});
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_FALSE(bench.master().has_fault()) << describe(bench.master().fault());
  bench.stop();
  // Each alone: 20 mm at 40 mm/s, 2 mm of braking past the switch and back at 2 mm/s, about 1.6 s;
  // one after the other they would take 3.2 s.
  EXPECT_LT(s, 2.4);
  EXPECT_NEAR(double(bench.drive(0).dictionary().get(0x6064, 0)) - 10'000, bench.drive(0).motor_position() - 0, 1.0);
  EXPECT_NEAR(double(bench.drive(1).dictionary().get(0x6064, 0)) - 590'000, bench.drive(1).motor_position() - 600'000, 1.0);
}

TEST(Cia402Homing, FailuresSayWhyAndLeaveTheDriveInCsp) {
  HomingBench bench({at(1, 1'000), at(2, 0)});
  Cia402Homing homing(bench.master(), bench.config());
  // Method 17 on a drive without a negative limit switch: the drive reports a homing error.
  try {
    homing.home({{0, 17, 10'000, 1'000, 100'000, 0}});
    ADD_FAILURE() << "homed without a switch";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("node 1: homing error"), std::string::npos) << e.what();
  }
  // A method the drive does not have: its SDO abort, named.
  try {
    homing.home({{0, 1, 10'000, 1'000, 100'000, 0}});
    ADD_FAILURE() << "method 1 accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("0x6098"), std::string::npos) << e.what();
  }
  bench.settle(50);
  EXPECT_FALSE(bench.master().has_fault()) << describe(bench.master().fault());
  bench.stop();
  EXPECT_EQ(bench.drive(0).dictionary().get(0x6061, 0), 8);
  EXPECT_EQ(bench.drive(0).dictionary().get(0x6064, 0), 1'000);
}

// Cancelled half-way (abort): the drive ramps down in homing mode, then goes back to CSP at rest, not homed.
TEST(Cia402Homing, CancelStopsTheSearchAndHomesNothing) {
  drive_sim::DriveSettings s = at(1, 100'000);
  s.negative_limit_switch = 0;
  HomingBench bench({s, at(2, 0)});
  Cia402Homing homing(bench.master(), bench.config());
  std::atomic<bool> cancel{false};
  std::jthread canceller([&cancel] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    cancel.store(true);
  });
  try {
    homing.home({{0, 17, 50'000, 2'000, 500'000, 0}}, &cancel);
    ADD_FAILURE() << "not cancelled";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "homing cancelled");
  }
  bench.settle(50);
  EXPECT_FALSE(bench.master().has_fault()) << describe(bench.master().fault());
  bench.stop();
  EXPECT_EQ(bench.drive(0).dictionary().get(0x6061, 0), 8);
  EXPECT_EQ(bench.drive(0).dictionary().get(0x606C, 0), 0) << "at rest";
  // About 0.3 s at 50 mm/s from 100 mm: on the way, far from the switch; the coordinate unchanged.
  const double motor = bench.drive(0).motor_position();
  EXPECT_GT(motor, 50'000);
  EXPECT_LT(motor, 95'000);
  EXPECT_NEAR(double(bench.drive(0).dictionary().get(0x6064, 0)), motor, 1.0);
}

}  // namespace
}  // namespace nurbsd::hal
