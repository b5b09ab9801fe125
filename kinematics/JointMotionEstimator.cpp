#include "kinematics/JointMotionEstimator.hpp"

#include <stdexcept>

namespace nurbsd::kinematics {

JointMotionEstimator::JointMotionEstimator(int joints) : joints_(joints) {
  if (joints < 1 || joints > kMaxJoints) throw std::invalid_argument("joint motion estimator: bad joint count");
  for (JointVector& q : q_) q.setZero(joints);
}

void JointMotionEstimator::push(double t, const JointVector& q) {
  if (count_ < 3) {
    q_[count_] = q;
    t_[count_] = t;
    ++count_;
    return;
  }
  q_[head_] = q;  // overwrite the oldest
  t_[head_] = t;
  head_ = (head_ + 1) % 3;
}

void JointMotionEstimator::quadratic_fit(JointMotion& out) const {
  const double t0 = time(0), t1 = time(1), t2 = time(2);
  const double d01 = t0 - t1, d02 = t0 - t2, d12 = t1 - t2;
  // Lagrange basis of the parabola through the samples: first and second derivative at t2.
  const double v0 = -d12 / (d01 * d02), v1 = d02 / (d01 * d12), v2 = -(d02 + d12) / (d02 * d12);
  const double a0 = 2.0 / (d01 * d02), a1 = -2.0 / (d01 * d12), a2 = 2.0 / (d02 * d12);
  out.velocity = v0 * sample(0) + v1 * sample(1) + v2 * sample(2);
  out.acceleration = a0 * sample(0) + a1 * sample(1) + a2 * sample(2);
}

void JointMotionEstimator::finite_difference(JointMotion& out) const {
  const double h1 = time(1) - time(0), h2 = time(2) - time(1);
  out.velocity = (sample(2) - sample(1)) / h2;
  out.acceleration = (out.velocity - (sample(1) - sample(0)) / h1) / (0.5 * (h1 + h2));
}

}  // namespace nurbsd::kinematics
