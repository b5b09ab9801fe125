// A/B/C in the KR6's Cartesian jog (machines/kr6r900-can.toml, simulated drives on the loopback bus):
// the tool turns about Z/Y/X of the base or the tool frame through the tool point, which stays; the
// turn keeps its speed ($VEL.ORI = SPEED) and the machine's orientation acceleration on what the
// drives are sent (read off the bus, forward kinematics of the counts); a turn into the wrist
// singularity stops short of it (continuous) or is refused with the reason (incremental).
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <thread>

#include "tests/tools/nurbsd/BusRecorder.hpp"
#include "tests/tools/nurbsd/Kr6ExecutorSuite.hpp"

namespace {

using namespace std::chrono_literals;
using nurbsd::daemon::ExecutorSnapshot;
using nurbsd::daemon::MotionJobExecutor;
using nurbsd::daemon::test::BusRecorder;

constexpr double deg = M_PI / 180.0;
constexpr double counts_per_deg = 1000.0;  // every drive of kr6r900-can.toml (sign 1, offset 0)
constexpr double hz = 400.0;               // [cycle] hz
constexpr double orientation_accel = 1000.0;  // [path] max_orientation_accel_deg_s2

class JogTurnKr6 : public nurbsd::daemon::test::Kr6ExecutorSuite<JogTurnKr6> {
 protected:
  // Every test starts at a joint pose of its own, by MDI: the sample's home (the wrist bent 45 deg).
  static void go_to(const char* axes) {
    const auto r = executor_->mdi(std::string("PTP ") + axes);
    ASSERT_TRUE(r.ok) << r.message;
    ASSERT_EQ(wait_end().fault, "");
  }
  void SetUp() override {
    reset_a_fault();
    go_to("{A1 0, A2 -90, A3 90, A4 0, A5 45, A6 0}");
  }
  static ExecutorSnapshot wait_end() { return Kr6ExecutorSuite::wait_end(30s); }
  static Eigen::Isometry3d pose() {
    const ExecutorSnapshot s = nurbsd::daemon::test::poll(*executor_);
    nurbsd::kinematics::JointVector q(6);
    for (int j = 0; j < 6; ++j) q[j] = s.joints.at(std::size_t(j)) * deg;
    return k().forward(q);
  }
  // The joints (rad) of every cycle's six targets.
  static std::vector<nurbsd::kinematics::JointVector> sent(const std::vector<BusRecorder::Cycle>& cycles) {
    std::vector<nurbsd::kinematics::JointVector> out;
    for (const auto& c : cycles) {
      if (c.target.size() < 6) continue;
      nurbsd::kinematics::JointVector q(6);
      for (int n = 1; n <= 6; ++n) q[n - 1] = c.target.at(n) / counts_per_deg * deg;
      out.push_back(q);
    }
    return out;
  }
  static double turn_between(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
    return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
  }
};

TEST_F(JogTurnKr6, IncrementalTurnsAboutToolAndBaseAxesKeepTheToolPoint) {
  const Eigen::Isometry3d before = pose();
  // C in the tool frame: about the tool's own X.
  const auto tool = executor_->jog("tool C 30 20");
  ASSERT_TRUE(tool.ok) << tool.message;
  ASSERT_EQ(wait_end().fault, "");
  const Eigen::Isometry3d after = pose();
  EXPECT_LT((after.translation() - before.translation()).norm(), 1e-6);
  const Eigen::Matrix3d expected = before.linear() * Eigen::AngleAxisd(20 * deg, Eigen::Vector3d::UnitX()).toRotationMatrix();
  EXPECT_LT(Eigen::AngleAxisd(after.linear().transpose() * expected).angle(), 1e-9);
  // A in the base frame: about the base's Z, back by 15 deg.
  const auto base = executor_->jog("base A 30 -15");
  ASSERT_TRUE(base.ok) << base.message;
  ASSERT_EQ(wait_end().fault, "");
  const Eigen::Isometry3d back = pose();
  EXPECT_LT((back.translation() - before.translation()).norm(), 1e-6);
  const Eigen::Matrix3d about_z = Eigen::AngleAxisd(-15 * deg, Eigen::Vector3d::UnitZ()).toRotationMatrix() * after.linear();
  EXPECT_LT(Eigen::AngleAxisd(back.linear().transpose() * about_z).angle(), 1e-9);
}

// What the drives are sent: over 10-cycle windows (25 ms; one count of 0.001 deg is 0.04 deg/s there)
// the turn rate stays within the jog's 40 deg/s and its change within the orientation acceleration.
TEST_F(JogTurnKr6, TheTurnSentToTheDrivesKeepsItsSpeedAndAccelerationAndTheToolPoint) {
  const Eigen::Isometry3d before = pose();
  BusRecorder bus(drives_->attach());
  ASSERT_TRUE(executor_->jog("tool B 40 30").ok);
  ASSERT_EQ(wait_end().fault, "");
  std::this_thread::sleep_for(50ms);
  const std::vector<nurbsd::kinematics::JointVector> joints = sent(bus.cycles());
  std::vector<Eigen::Isometry3d> poses;
  for (const auto& q : joints) poses.push_back(k().forward(q));
  ASSERT_GT(poses.size(), 300u);
  constexpr std::size_t w = 10;
  const double window_s = w / hz;
  double fastest = 0.0, hardest = 0.0, strayed = 0.0, joint_speed = 0.0, joint_accel = 0.0;
  std::size_t first = poses.size(), last = 0;
  for (std::size_t i = 0; i + 2 * w < poses.size(); ++i) {
    for (int j = 0; j < 6; ++j) {
      const auto& limit = k().joints()[std::size_t(j)];
      const double v = std::abs(joints[i + w][j] - joints[i][j]) / window_s;
      const double a = std::abs(joints[i + 2 * w][j] - 2 * joints[i + w][j] + joints[i][j]) / (window_s * window_s);
      joint_speed = std::max(joint_speed, v / limit.max_velocity);
      joint_accel = std::max(joint_accel, a / limit.max_accel);
    }
    const double w0 = turn_between(poses[i], poses[i + w]) / window_s / deg;
    const double w1 = turn_between(poses[i + w], poses[i + 2 * w]) / window_s / deg;
    fastest = std::max(fastest, w0);
    hardest = std::max(hardest, std::abs(w1 - w0) / window_s);
    strayed = std::max(strayed, (poses[i].translation() - before.translation()).norm());
    if (turn_between(poses[i], poses[i + 1]) > 0) first = std::min(first, i), last = std::max(last, i + 1);
  }
  EXPECT_LE(fastest, 40.0 * 1.01) << "deg/s";
  EXPECT_GT(fastest, 40.0 * 0.95) << "deg/s: a 30 deg turn reaches its speed";
  EXPECT_LE(hardest, orientation_accel * 1.05) << "deg/s^2";
  EXPECT_LT(strayed, 0.05) << "mm: the tool point stays (the drives' resolution)";
  EXPECT_LE(joint_speed, 1.0) << "of a joint's speed limit";
  EXPECT_LE(joint_accel, 1.0) << "of a joint's acceleration limit";
  RecordProperty("turn_joint_accel_share", std::to_string(joint_accel));
  // At least the time the speed limit allows, and not much more: 30 / 40 s plus the ramps.
  const double moving_s = double(last - first) / hz;
  EXPECT_GE(moving_s, 30.0 / 40.0);
  EXPECT_LT(moving_s, 30.0 / 40.0 + 0.2);
  RecordProperty("turn_30_deg_at_40_deg_s_s", std::to_string(moving_s));
}

TEST_F(JogTurnKr6, NearTheWristSingularityATurnIsRefusedWithTheReasonAndNothingMoves) {
  // The wrist nearly straight: A4 and A6 almost in line, so the tool hardly turns about the normal
  // to A5's and A6's axes (the tool's X here; the base's Z with the forearm along the base's X).
  go_to("{A1 0, A2 -90, A3 90, A4 0, A5 2, A6 0}");
  const Eigen::Isometry3d before = pose();
  const auto incremental = executor_->jog("tool C 30 10");
  EXPECT_FALSE(incremental.ok);
  EXPECT_TRUE(incremental.message.starts_with("jog C: near a singularity: joint 'joint_a")) << incremental.message;
  EXPECT_NE(incremental.message.find("A5 away from 0"), std::string::npos) << incremental.message;
  const auto continuous = executor_->jog("base A -30");
  EXPECT_FALSE(continuous.ok);
  EXPECT_TRUE(continuous.message.starts_with("jog A: near a singularity")) << continuous.message;
  RecordProperty("singular_turn_refusal", incremental.message);
  // About the tool's own Z (A6 alone) it turns.
  ASSERT_TRUE(executor_->jog("tool A 30 10").ok);
  ASSERT_EQ(wait_end().fault, "");
  go_to("{A1 0, A2 -90, A3 90, A4 0, A5 2, A6 0}");
  // A turn of more than 179 deg would go the shorter way round: refused.
  const auto big = executor_->jog("tool B 30 200");
  EXPECT_FALSE(big.ok);
  EXPECT_EQ(big.message, "jog B by 200.000 deg: one jog turns the tool at most 179 deg (a turn takes the shorter way "
                         "round): jog again");
  std::this_thread::sleep_for(50ms);
  EXPECT_LT((pose().translation() - before.translation()).norm(), 1e-9);
  EXPECT_LT(turn_between(pose(), before), 1e-12);
}

// Held, a turn runs while the keep-alive comes and stops on its ramp after it stops, about its axis only.
TEST_F(JogTurnKr6, AContinuousTurnRunsWhileKeptAliveAndStopsOnItsRamp) {
  const Eigen::Isometry3d before = pose();
  ASSERT_TRUE(executor_->jog("tool C 20").ok);
  for (int i = 0; i < 8; ++i) {
    std::this_thread::sleep_for(40ms);
    nurbsd::daemon::test::poll(*executor_);
    ASSERT_TRUE(executor_->jog("tool C 20").ok);
  }
  ASSERT_EQ(wait_end().fault, "");
  const Eigen::Isometry3d after = pose();
  const Eigen::AngleAxisd turned(before.linear().transpose() * after.linear());
  EXPECT_GT(turned.angle(), 1.0 * deg);   // 0.32 s kept alive at up to 20 deg/s
  EXPECT_LT(turned.angle(), 30.0 * deg);  // stopped long before the 179 deg the jog planned
  EXPECT_GT(turned.axis().dot(Eigen::Vector3d::UnitX()), 1 - 1e-9) << "about the tool's own +X";
  EXPECT_LT((after.translation() - before.translation()).norm(), 1e-6);
}

}  // namespace
