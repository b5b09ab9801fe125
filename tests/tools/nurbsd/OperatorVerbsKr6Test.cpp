// The operator's verbs on the KR6 R900 with CAN drives (machines/kr6r900-can.toml), simulated on the
// loopback bus: a joint jog, a Cartesian jog in the tool frame, MDI in KRL with its modal $VEL.CP.
// Where the robot ends is checked against the machine's own forward kinematics.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include <fmt/format.h>

#include "interp/krl/KukaFrame.hpp"
#include "tests/UnderAddressSanitizer.hpp"
#include "tests/tools/nurbsd/SimulatedExecutor.hpp"

namespace {

using namespace std::chrono_literals;
using nurbsd::daemon::ExecutorSnapshot;
using nurbsd::daemon::MotionJobExecutor;

class OperatorVerbsKr6 : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { executor_ = nurbsd::daemon::test::simulated_executor(NURBSD_KR6_TOML, drives_); }
  static void TearDownTestSuite() {
    delete executor_;
    executor_ = nullptr;
    drives_.reset();
  }
  static ExecutorSnapshot wait_end() {
    const auto until = std::chrono::steady_clock::now() + 30s;
    ExecutorSnapshot s;
    do {
      executor_->poll(s);
      if (s.finished || !s.fault.empty()) return s;
      std::this_thread::sleep_for(5ms);
    } while (std::chrono::steady_clock::now() < until);
    ADD_FAILURE() << "the motion did not end";
    return s;
  }
  static nurbsd::kinematics::JointVector joints() {
    ExecutorSnapshot s;
    executor_->poll(s);
    const auto& k = *executor_->machine().kinematics.kinematics;
    nurbsd::kinematics::JointVector q(k.joint_count());
    for (int j = 0; j < k.joint_count(); ++j) q[j] = nurbsd::kinematics::from_user_units(k.joints()[std::size_t(j)], s.joints.at(std::size_t(j)));
    return q;
  }
  static Eigen::Isometry3d pose() { return executor_->machine().kinematics.kinematics->forward(joints()); }

  static MotionJobExecutor* executor_;
  static std::shared_ptr<nurbsd::daemon::SimulatedDrives> drives_;
};

MotionJobExecutor* OperatorVerbsKr6::executor_ = nullptr;
std::shared_ptr<nurbsd::daemon::SimulatedDrives> OperatorVerbsKr6::drives_;

// The KR6's absolute encoders: `home` confirms every joint, joint by joint, and nothing moves.
TEST_F(OperatorVerbsKr6, HomingWithAbsoluteEncodersMovesNothing) {
  const auto q0 = joints();
  ExecutorSnapshot s;
  executor_->poll(s);
  EXPECT_EQ(s.not_homed, "joint_a1,joint_a2,joint_a3,joint_a4,joint_a5,joint_a6");
  EXPECT_FALSE(executor_->home("A7").ok);
  const auto a3 = executor_->home("joint_a3");
  ASSERT_TRUE(a3.ok) << a3.message;
  EXPECT_EQ(a3.message, "homing 'joint_a3' in 1 step(s)");
  s = wait_end();
  ASSERT_EQ(s.fault, "");
  EXPECT_EQ(s.homed, "joint_a3");
  const auto all = executor_->home("");
  ASSERT_TRUE(all.ok) << all.message;
  EXPECT_EQ(all.message, "homing every joint in 6 step(s)");
  s = wait_end();
  ASSERT_EQ(s.fault, "");
  EXPECT_EQ(s.homed, "joint_a1,joint_a2,joint_a3,joint_a4,joint_a5,joint_a6");
  EXPECT_EQ(s.not_homed, "");
  EXPECT_LT((joints() - q0).cwiseAbs().maxCoeff(), 1e-9);
}

TEST_F(OperatorVerbsKr6, JointJogMovesThatJointOnly) {
  const auto q0 = joints();
  const auto a1 = executor_->jog("A1 20 5");
  ASSERT_TRUE(a1.ok) << a1.message;
  const auto s = wait_end();
  ASSERT_TRUE(s.fault.empty()) << s.fault;
  const auto q1 = joints();
  EXPECT_NEAR((q1[0] - q0[0]) * 180.0 / M_PI, 5.0, 1e-6);
  for (int j = 1; j < 6; ++j) EXPECT_NEAR(q1[j], q0[j], 1e-9) << "joint " << j + 1;
  ASSERT_TRUE(executor_->jog("joint_a1 20 -5").ok);
  ASSERT_TRUE(wait_end().fault.empty());
  EXPECT_NEAR(joints()[0], q0[0], 1e-9);
}

TEST_F(OperatorVerbsKr6, CartesianJogInTheToolFrameMovesAlongToolAxesKeepingTheOrientation) {
  const Eigen::Isometry3d before = pose();
  const auto tool = executor_->jog("tool Z 50 10");
  ASSERT_TRUE(tool.ok) << tool.message;
  ASSERT_TRUE(wait_end().fault.empty());
  const Eigen::Isometry3d after = pose();
  const Eigen::Vector3d moved = after.translation() - before.translation();
  const Eigen::Vector3d expected = before.linear() * Eigen::Vector3d(0, 0, 10);
  EXPECT_LT((moved - expected).norm(), 1e-6) << moved.transpose();
  EXPECT_LT(Eigen::AngleAxisd(after.linear().transpose() * before.linear()).angle(), 1e-9);
  // And up in the base frame: along base Z, whatever the tool's attitude (down, to the drives' counts).
  const auto base = executor_->jog("base Z 50 10");
  ASSERT_TRUE(base.ok) << base.message;
  ASSERT_TRUE(wait_end().fault.empty());
  EXPECT_LT((pose().translation() - after.translation() - Eigen::Vector3d(0, 0, 10)).norm(), 1e-6);
}

TEST_F(OperatorVerbsKr6, MdiInKrlRunsFromHereAndKeepsVelCp) {
  const Eigen::Isometry3d start = pose();
  // KRL's A B C are of KUKA's tool frame (X along the tool): the kinematics' tool frame turned by -90 deg about Y.
  const Eigen::Vector3d abc = nurbsd::interp::krl::abc_deg_of(
      start.linear() * Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix());
  const Eigen::Vector3d p = start.translation() + Eigen::Vector3d(20, -10, 5);
  const std::string lin = fmt::format("LIN {{X {:.6f}, Y {:.6f}, Z {:.6f}, A {:.6f}, B {:.6f}, C {:.6f}}}", p.x(), p.y(),
                                      p.z(), abc.x(), abc.y(), abc.z());
  // Without $VEL.CP the LIN is refused at its line, as LOAD would refuse it.
  const auto refused = executor_->mdi(lin);
  ASSERT_FALSE(refused.ok);
  EXPECT_TRUE(refused.message.starts_with("mdi.src:1:")) << refused.message;
  const auto moved = executor_->mdi("$VEL.CP = 0.1 | " + lin);
  ASSERT_TRUE(moved.ok) << moved.message;
  ASSERT_TRUE(wait_end().fault.empty());
  EXPECT_LT((pose().translation() - p).norm(), 1e-6);
  // $VEL.CP holds for the next MDI.
  const Eigen::Vector3d s = start.translation();
  const auto back = executor_->mdi(fmt::format("LIN {{X {:.6f}, Y {:.6f}, Z {:.6f}, A {:.6f}, B {:.6f}, C {:.6f}}}", s.x(),
                                               s.y(), s.z(), abc.x(), abc.y(), abc.z()));
  ASSERT_TRUE(back.ok) << back.message;
  ASSERT_TRUE(wait_end().fault.empty());
  EXPECT_LT((pose().translation() - s).norm(), 1e-6);
  // An unknown joint and a statement KRL does not have are refused with the reason.
  const auto axis = executor_->jog("A7 10 1");
  EXPECT_FALSE(axis.ok);
  EXPECT_NE(axis.message.find("unknown axis 'A7'"), std::string::npos) << axis.message;
  EXPECT_FALSE(executor_->mdi("BAS(#INITMOV, 0)").ok);
}

TEST_F(OperatorVerbsKr6, ContinuousCartesianJogRunsAlongItsAxisWhileKeptAliveAndStopsOnItsRamp) {
  const Eigen::Isometry3d before = pose();
  const auto jog = executor_->jog("base Y 40");
  ASSERT_TRUE(jog.ok) << jog.message;
  for (int i = 0; i < 8; ++i) {
    std::this_thread::sleep_for(40ms);
    ExecutorSnapshot s;
    executor_->poll(s);
    ASSERT_TRUE(executor_->jog("base Y 40").ok);
  }
  ASSERT_TRUE(wait_end().fault.empty());
  const Eigen::Isometry3d after = pose();
  const Eigen::Vector3d moved = after.translation() - before.translation();
#if !defined(NURBSD_UNDER_ASAN)  // how far 0.32 s of wall time goes is a Release figure: ASan slows the loop
  EXPECT_GT(moved.y(), 4.0);   // 0.32 s kept alive at up to 40 mm/s (450 mm/s^2 ramps)
#endif
  EXPECT_GT(moved.y(), 0.0);
  EXPECT_LT(moved.y(), 30.0);  // stopped long before the robot's reach along +Y
  EXPECT_LT(std::hypot(moved.x(), moved.z()), 1e-6);
  EXPECT_LT(Eigen::AngleAxisd(after.linear().transpose() * before.linear()).angle(), 1e-9);
}

}  // namespace
