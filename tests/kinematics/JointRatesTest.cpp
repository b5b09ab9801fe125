#include "kinematics/JointRates.hpp"

#include <gtest/gtest.h>

#include "KinematicsTestSupport.hpp"
#include "kinematics/GantryXyz.hpp"
#include "tools/machine-file/MachineFile.hpp"

namespace nurbsd::kinematics {
namespace {

// Tool twist of a short joint-space step, from two poses.
Twist twist_between(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double dt) {
  Twist t;
  t.head<3>() = (b.translation() - a.translation()) / dt;
  const Eigen::AngleAxisd r(b.linear() * a.linear().transpose());
  t.tail<3>() = r.angle() * r.axis() / dt;
  return t;
}

// Second method: the rates that produced a small motion come back from its twist.
TEST(JointRates, RobotRatesReproduceTheMotion) {
  std::mt19937_64 rng(31);
  int checked = 0;
  for (const Kinematics* kin : {static_cast<const Kinematics*>(&test::kr6()), static_cast<const Kinematics*>(&test::ur5())}) {
    for (int k = 0; k < 200; ++k) {
      const JointVector q = test::random_joints(*kin, rng, 0.2);
      JointVector qdot(6);
      for (int i = 0; i < 6; ++i) qdot[i] = std::uniform_real_distribution<double>(-1, 1)(rng);
      const double dt = 1e-7;
      // Central difference of the pose around q.
      const Twist twist = twist_between(kin->forward(q - qdot * (dt / 2)), kin->forward(q + qdot * (dt / 2)), dt);
      JointVector rates;
      const JointRatesResult r = joint_rates(*kin, q, twist, rates);
      if (r.smallest_singular < 1e-2) continue;  // ill-conditioned: the difference quotient is not precise enough
      ASSERT_TRUE(r.ok);
      EXPECT_LT((rates - qdot).cwiseAbs().maxCoeff(), 1e-5) << k;
      ++checked;
    }
  }
  EXPECT_GT(checked, 300);
}

TEST(JointRates, AtTheWristSingularityTheRatesAreUnbounded) {
  const JointVector q = test::joints6(0.2, -1.2, 1.0, 0.4, 0.0, 0.3);
  JointVector rates;
  const JointRatesResult r = joint_rates(test::kr6(), q, Twist::UnitX(), rates);
  EXPECT_FALSE(r.ok);
  EXPECT_LT(r.smallest_singular, 1e-9);
}

TEST(JointRates, GantryDualMotorsTurnTogether) {
  const MachineKinematics gantry = machine::load_machine_kinematics(test::machine_path("gantry-xyz.toml"));
  Twist v = Twist::Zero();
  v.head<3>() << 10, 20, -5;
  JointVector rates;
  ASSERT_TRUE(joint_rates(*gantry.kinematics, JointVector::Constant(4, 100.0), v, rates).ok);
  ASSERT_EQ(rates.size(), 4);
  EXPECT_NEAR(rates[0], 10, 1e-12);
  EXPECT_NEAR(rates[1], 20, 1e-12);   // Y1
  EXPECT_NEAR(rates[2], -20, 1e-12);  // Y2, mounted mirrored
  EXPECT_NEAR(rates[3], 5, 1e-12);    // Z counts downwards
}

}  // namespace
}  // namespace nurbsd::kinematics
