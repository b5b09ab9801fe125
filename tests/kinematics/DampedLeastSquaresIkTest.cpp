#include "kinematics/DampedLeastSquaresIk.hpp"

#include <gtest/gtest.h>

#include "KinematicsTestSupport.hpp"

namespace nurbsd::kinematics {
namespace {

using test::joints6;
using test::kMetre;
using test::orientation_error;
using test::position_error;
using test::ur5;

// Seeds near the configuration a pose came from (a setpoint's predecessor): the solver lands on
// the pose to 1e-9 m and 1e-9 rad.
TEST(DampedLeastSquaresIk, Ur5RoundTripFromNearbySeeds) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> noise(-0.1, 0.1);
  int singular_skipped = 0;
  for (int k = 0; k < 2000; ++k) {
    const JointVector q = test::random_joints(ur5(), rng);
    Jacobian j;
    ur5().jacobian(q, j);
    if (Eigen::JacobiSVD<Eigen::Matrix<double, 6, 6>>(j).singularValues()(5) < 1e-2) {
      ++singular_skipped;  // DLS trades accuracy for bounded steps there, by design
      continue;
    }
    JointVector seed = q;
    for (int i = 0; i < 6; ++i) seed[i] += noise(rng);
    const Eigen::Isometry3d pose = ur5().forward(q);
    JointVector got;
    const IkResult r = ur5().inverse(pose, seed, got);
    ASSERT_TRUE(r) << k << ": " << describe(r, ur5());
    EXPECT_LT(position_error(ur5().forward(got), pose), 1e-9 * kMetre) << k;
    EXPECT_LT(orientation_error(ur5().forward(got), pose), 1e-9) << k;
  }
  EXPECT_LT(singular_skipped, 200);
}

TEST(DampedLeastSquaresIk, FollowsAPathFromTheLastSetpoint) {
  const JointVector from = joints6(0.2, -1.6, 1.4, -1.2, -1.5, 0.3);
  const JointVector to = joints6(1.0, -1.1, 0.9, -0.7, -1.2, 1.5);
  JointVector seed = from;
  for (int i = 0; i <= 500; ++i) {
    const JointVector q = from + (to - from) * (i / 500.0);
    JointVector got;
    ASSERT_TRUE(ur5().inverse(ur5().forward(q), seed, got)) << i;
    EXPECT_LT((got - q).cwiseAbs().maxCoeff(), 1e-8) << i;
    seed = got;
  }
}

TEST(DampedLeastSquaresIk, OutOfReachDoesNotConvergeWithinTheBound) {
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(2000, 0, 500);
  const JointVector seed = joints6(0.2, -1.6, 1.4, -1.2, -1.5, 0.3);
  JointVector got;
  const IkResult r = ur5().inverse(far, seed, got);
  EXPECT_EQ(r.status, IkStatus::not_converged);
  EXPECT_NE(describe(r, ur5()).find("did not converge"), std::string::npos);
}

}  // namespace
}  // namespace nurbsd::kinematics
