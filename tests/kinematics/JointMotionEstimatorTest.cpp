#include "kinematics/JointMotionEstimator.hpp"

#include <gtest/gtest.h>

namespace nurbsd::kinematics {
namespace {

// q_i(t) = a_i t^2 + b_i t + c_i: the fit's slope and curvature at the newest sample are
// 2 a t + b and 2 a, exactly, on any spacing; backward differences lag by a * h.
JointVector quadratic(double t, JointVector& velocity, JointVector& accel) {
  const double a[3] = {0.5, -3.0, 12.0}, b[3] = {1.0, 0.25, -7.0}, c[3] = {0.1, 2.0, -1.0};
  JointVector q(3);
  velocity.resize(3);
  accel.resize(3);
  for (int i = 0; i < 3; ++i) {
    q[i] = a[i] * t * t + b[i] * t + c[i];
    velocity[i] = 2 * a[i] * t + b[i];
    accel[i] = 2 * a[i];
  }
  return q;
}

TEST(JointMotionEstimator, QuadraticFitIsExactOnQuadraticMotion) {
  JointMotionEstimator est(3);
  const double h = 0.001;
  JointVector v, a;
  JointMotion m;
  for (int k = 0; k < 50; ++k) {
    const double t = 0.3 + k * h;
    est.push(t, quadratic(t, v, a));
    ASSERT_EQ(est.ready(), k >= 2);
    if (!est.ready()) continue;
    est.quadratic_fit(m);
    EXPECT_LT((m.velocity - v).cwiseAbs().maxCoeff(), 1e-9) << k;
    EXPECT_LT((m.acceleration - a).cwiseAbs().maxCoeff(), 1e-5) << k;  // 1/h^2 amplifies rounding
  }
}

TEST(JointMotionEstimator, QuadraticFitIsExactOnUnevenSpacing) {
  JointMotionEstimator est(3);
  JointVector v, a;
  for (const double t : {1.0, 1.5, 1.7}) est.push(t, quadratic(t, v, a));
  JointMotion m;
  est.quadratic_fit(m);
  EXPECT_LT((m.velocity - v).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((m.acceleration - a).cwiseAbs().maxCoeff(), 1e-11);
}

TEST(JointMotionEstimator, FiniteDifferencesLagByHalfACycle) {
  JointMotionEstimator est(3);
  const double h = 0.002;
  JointVector v, a;
  for (int k = 0; k < 3; ++k) est.push(k * h, quadratic(k * h, v, a));
  JointMotion m;
  est.finite_difference(m);
  // Backward difference = slope at the midpoint t - h/2, i.e. v - a h / 2; curvature exact.
  EXPECT_LT((m.velocity - (v - a * (h / 2))).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_GT((m.velocity - v).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_LT((m.acceleration - a).cwiseAbs().maxCoeff(), 1e-5);
}

TEST(JointMotionEstimator, ResetStartsOver) {
  JointMotionEstimator est(1);
  JointVector q = JointVector::Zero(1);
  for (int k = 0; k < 4; ++k) est.push(k, q);
  EXPECT_TRUE(est.ready());
  est.reset();
  EXPECT_FALSE(est.ready());
}

}  // namespace
}  // namespace nurbsd::kinematics
