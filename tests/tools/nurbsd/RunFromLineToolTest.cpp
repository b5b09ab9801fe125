// Run from a line after a tool change (issue 21), on the gantry's simulated drives (`--bus sim`): the
// lines before load tool 2 (T2 M6) and apply its length with a G43 that names no H. The run from a
// later line first stands at rest for the change to tool 2 (as the full run does at its M6) until
// the operator resumes, then approaches and cuts with tool 2's 75 mm length in force: where the
// machine ends is the program's point plus G54 plus that length (closed form from the machine file),
// whether the line is reached at rest (G61: the full run's own setpoints) or blended into (G64: the
// program from the line, told tool 2 is in the spindle by M61 Q2).
#include "tools/nurbsd/MotionJobExecutor.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "tests/tools/nurbsd/ExecutorOnSimulatedDrives.hpp"

namespace {

using namespace std::chrono_literals;
using nurbsd::daemon::ExecutorSnapshot;
using nurbsd::daemon::MotionJobExecutor;

constexpr double tool_2_length_mm = 75.0;  // gantry-xyz.toml [[tools]] number = 2

std::string program(const char* path_mode) {
  return std::string("G21 G90 G17 G54 ") + path_mode +
         "\n"
         "T2 M6\n"
         "G43\n"
         "G0 X20 Y10 Z-20\n"
         "G1 Z-30 F600\n"
         "G1 X60\n"
         "G1 Y40\n"
         "M2\n";
}

class RunFromLineTool : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    executor_ = nurbsd::daemon::test::executor_on_simulated_drives(NURBSD_GANTRY_TOML, drives_).release();
  }
  static void TearDownTestSuite() {
    delete executor_;
    executor_ = nullptr;
    drives_.reset();
  }
  void SetUp() override {
    if (!poll().fault.empty()) ASSERT_TRUE(executor_->reset().ok);
  }
  static ExecutorSnapshot poll() { return nurbsd::daemon::test::poll(*executor_); }
  template <typename F>
  static ExecutorSnapshot poll_until(F done) {
    return nurbsd::daemon::test::poll_until(*executor_, done, 30s);
  }
  static Eigen::Vector3d machine_position() {
    const ExecutorSnapshot s = poll();
    const auto& k = *executor_->machine().kinematics.kinematics;
    nurbsd::kinematics::JointVector q(k.joint_count());
    for (int j = 0; j < k.joint_count(); ++j)
      q[j] = nurbsd::kinematics::from_user_units(k.joints()[std::size_t(j)], s.joints.at(std::size_t(j)));
    return k.forward(q).translation();
  }
  // From line 6: the change to tool 2 first, nothing moving until resumed; then the rest of the job.
  static void run_from_line_6(const char* path_mode, const char* how) {
    const auto loaded = executor_->load({"tool.ngc", {}, program(path_mode)});
    ASSERT_TRUE(loaded.ok) << loaded.message;
    const auto check = executor_->start_at(6, true);
    ASSERT_TRUE(check.ok) << check.message;
    EXPECT_NE(check.message.find("approach the change to tool 2 (the lines before load it: resume once it is in the "
                                 "spindle), then up to Z"),
              std::string::npos)
        << check.message;
    EXPECT_NE(check.message.find(how), std::string::npos) << check.message;
    const Eigen::Vector3d before = machine_position();
    const auto started = executor_->start_at(6, false);
    ASSERT_TRUE(started.ok) << started.message;
    const ExecutorSnapshot at_change = poll_until([](const ExecutorSnapshot& s) { return !s.stop.empty() || !s.fault.empty(); });
    EXPECT_EQ(at_change.stop, "change to tool 2 (M6 at line 2)");
    EXPECT_TRUE(at_change.stop_needs_resume);
    std::this_thread::sleep_for(300ms);
    EXPECT_LT((machine_position() - before).norm(), 1e-9) << "nothing moves before the operator resumes";
    ASSERT_TRUE(executor_->resume().ok);
    const ExecutorSnapshot end = poll_until([](const ExecutorSnapshot& s) { return s.finished || !s.fault.empty(); });
    ASSERT_EQ(end.fault, "");
    EXPECT_EQ(end.tool, 2);
    const Eigen::Vector3d g54 = executor_->machine().interpreter.work_offsets.at(54);
    const Eigen::Vector3d expected = g54 + Eigen::Vector3d(60, 40, -30 + tool_2_length_mm);
    EXPECT_LT((machine_position() - expected).norm(), 1e-6) << machine_position().transpose();
  }

  static MotionJobExecutor* executor_;
  static std::shared_ptr<nurbsd::daemon::SimulatedDrives> drives_;
};

MotionJobExecutor* RunFromLineTool::executor_ = nullptr;
std::shared_ptr<nurbsd::daemon::SimulatedDrives> RunFromLineTool::drives_;

TEST_F(RunFromLineTool, AtRestTheToolChangeStandsFirstAndItsLengthHolds) {
  run_from_line_6("G61", "then the full run's own setpoints from there");
}

TEST_F(RunFromLineTool, BlendedIntoTheProgramFromTheLineKnowsTheToolInTheSpindle) {
  run_from_line_6("G64 P0.5", "then from rest");
}

}  // namespace
