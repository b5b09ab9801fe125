#include "kinematics/JointLimitCheck.hpp"

#include <gtest/gtest.h>

namespace nurbsd::kinematics {
namespace {

std::vector<JointLimit> two_joints() {
  JointLimit a{"a1", JointType::revolute, -1, 1, 2.0, 10.0};
  JointLimit b{"x", JointType::linear, 0, 100, 50.0, 200.0};
  return {a, b};
}

JointMotion motion(double va, double aa, double vb, double ab) {
  JointMotion m;
  m.velocity.resize(2);
  m.acceleration.resize(2);
  m.velocity << va, vb;
  m.acceleration << aa, ab;
  return m;
}

TEST(JointLimitCheck, FactorIsTheTimeStretchThatBringsEveryJointInside) {
  const auto limits = two_joints();
  // a1 at 3 rad/s (1.5x its speed); x at 800 mm/s^2 (4x its acceleration: stretch sqrt(4) = 2).
  const JointMotion m = motion(3.0, 0.0, 10.0, -800.0);
  const JointLoad load = joint_load(limits, m);
  EXPECT_DOUBLE_EQ(load.factor, 2.0);
  EXPECT_EQ(load.joint, 1);
  EXPECT_TRUE(load.by_acceleration);
  EXPECT_EQ(describe(load, limits, m), "joint 'x' needs 800 mm/s^2, limit 200 mm/s^2");

  // Stretching time by the factor scales speeds by 1/k and accelerations by 1/k^2: all inside.
  const double k = load.factor;
  const JointLoad after = joint_load(limits, motion(3.0 / k, 0.0, 10.0 / k, -800.0 / (k * k)));
  EXPECT_LE(after.factor, 1.0 + 1e-15);
}

TEST(JointLimitCheck, SpeedBoundJointIsNamedInDegrees) {
  const auto limits = two_joints();
  const JointMotion m = motion(-3.0, 1.0, 0.0, 0.0);
  const JointLoad load = joint_load(limits, m);
  EXPECT_DOUBLE_EQ(load.factor, 1.5);
  EXPECT_EQ(load.joint, 0);
  EXPECT_FALSE(load.by_acceleration);
  EXPECT_NE(describe(load, limits, m).find("joint 'a1' needs 171.8"), std::string::npos) << describe(load, limits, m);
}

}  // namespace
}  // namespace nurbsd::kinematics
