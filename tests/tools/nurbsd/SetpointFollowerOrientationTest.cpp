// The real-time side on the KR6: SetpointFollower solves each setpoint's pose with the orientation
// the setpoint carries, and with the machine's fixed tool orientation when it carries none. The
// joints it commands are checked by forward kinematics against the pose asked for.
#include "tools/nurbsd/SetpointFollower.hpp"

#include <gtest/gtest.h>

#include <array>
#include <numbers>

#include "tools/machine-file/MachineFile.hpp"

namespace {

using nurbsd::daemon::MotionSetpoint;
using nurbsd::daemon::SetpointFollower;

struct Kr6Follower : ::testing::Test {
  const nurbsd::kinematics::MachineKinematics machine = nurbsd::machine::load_machine_kinematics(NURBSD_KR6_TOML);
  SetpointFollower follower{machine, 16};
  std::array<double, 6> actual{}, target{};
  nurbsd::hal::JointIo io{actual, target, true, false};

  // One cycle with sp queued; the pose the commanded joints reach.
  Eigen::Isometry3d follow(const MotionSetpoint& sp) {
    EXPECT_TRUE(follower.queue().push(sp));
    follower.update({}, io);
    EXPECT_EQ(follower.phase(), SetpointFollower::Phase::following);
    nurbsd::kinematics::JointVector q(6);
    const auto joints = machine.kinematics->joints();
    for (int j = 0; j < 6; ++j) q[j] = nurbsd::kinematics::from_user_units(joints[std::size_t(j)], target[std::size_t(j)]);
    return machine.kinematics->forward(q);
  }
};

TEST_F(Kr6Follower, SolvesWithTheSetpointsOrientationOrTheFixedOne) {
  // Start from the joints at G54 with the tool down (the first IK is seeded from them).
  const std::array<double, 6> at_g54{0.0, -45.110888760, 118.458430912, 0.0, 16.652457848, 0.0};
  target = actual = at_g54;
  follower.begin(7);
  follower.primed();
  MotionSetpoint sp;
  sp.job = 7;
  sp.machine = {510.0, 5.0, 250.0};
  const Eigen::Isometry3d fixed = follow(sp);
  EXPECT_LT((fixed.translation() - Eigen::Vector3d(510, 5, 250)).norm(), 1e-9);
  EXPECT_LT(Eigen::Quaterniond(fixed.linear()).angularDistance(machine.tool_orientation), 1e-9);

  // The tool down and turned 10 degrees about the vertical: the quaternion it carries (w, x, y, z).
  const Eigen::Quaterniond turned =
      Eigen::Quaterniond(Eigen::AngleAxisd(10 * std::numbers::pi / 180, Eigen::Vector3d::UnitZ())) * machine.tool_orientation;
  sp.machine = {511.0, 5.0, 250.0};
  sp.orientation = {turned.w(), turned.x(), turned.y(), turned.z()};
  sp.has_orientation = true;
  const Eigen::Isometry3d carried = follow(sp);
  EXPECT_LT((carried.translation() - Eigen::Vector3d(511, 5, 250)).norm(), 1e-9);
  EXPECT_LT(Eigen::Quaterniond(carried.linear()).angularDistance(turned), 1e-9);
}

}  // namespace
