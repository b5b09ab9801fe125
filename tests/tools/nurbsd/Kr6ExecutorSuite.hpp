#pragma once
// Test bench: one MotionJobExecutor per test suite on the KR6 with CAN drives (NURBSD_KR6_TOML,
// machines/kr6r900-can.toml) on simulated drives, kept across the suite's tests because bringing the
// six drives up is the slow part. Suite is the deriving fixture, so that each suite has its own.
#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <thread>

#include "tests/tools/nurbsd/ExecutorOnSimulatedDrives.hpp"

namespace nurbsd::daemon::test {

template <typename Suite>
class Kr6ExecutorSuite : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // What the drives are sent is the point of these suites, not the loop's timing: on two cores shared
    // with builds the planning thread gets a long lead and the simulated drives' lag a wide window.
    executor_ = executor_on_simulated_drives(NURBSD_KR6_TOML, drives_, [](auto& m) {
                  m.bus->planner_lead_ms = 400;
                  m.bus->following_error_window = 5000;
                }).release();
  }
  static void TearDownTestSuite() {
    delete executor_;
    executor_ = nullptr;
    drives_.reset();
  }
  // A test that ended in a fault leaves a stop along the path: it ends before the reset.
  static void reset_a_fault() {
    if (poll(*executor_).fault.empty()) return;
    std::this_thread::sleep_for(std::chrono::seconds(2));
    ASSERT_TRUE(executor_->reset().ok);
  }
  static ExecutorSnapshot wait_end(std::chrono::seconds timeout) {
    return poll_until(*executor_, [](const ExecutorSnapshot& x) { return x.finished || !x.fault.empty(); }, timeout);
  }
  static const kinematics::Kinematics& k() { return *executor_->machine().kinematics.kinematics; }

  inline static MotionJobExecutor* executor_ = nullptr;
  inline static std::shared_ptr<SimulatedDrives> drives_;
};

}  // namespace nurbsd::daemon::test
