#pragma once
// Joint speeds and accelerations from the last three setpoints. Yang & Red (eqs. 24-25) fit the
// parabola q(t) = a t^2 + b t + c through three samples; its slope and curvature at the newest
// sample are exact for any motion up to second order, where plain backward differences lag by
// half a cycle. Fixed storage: pushing a setpoint never allocates.
#include "kinematics/JointSpace.hpp"

namespace nurbsd::kinematics {

struct JointMotion {
  JointVector velocity;      // per s
  JointVector acceleration;  // per s^2
};

class JointMotionEstimator {
 public:
  explicit JointMotionEstimator(int joints);

  int joint_count() const { return joints_; }
  void reset() { count_ = 0; }
  // Adds the setpoint q at time t (strictly after the previous one).
  void push(double t, const JointVector& q);
  // True once three setpoints are in.
  bool ready() const { return count_ >= 3; }

  // The parabola through the last three samples, differentiated at the newest (needs ready()).
  void quadratic_fit(JointMotion& out) const;
  // Backward differences: (q2 - q1) / h2 and the slope change over the mean spacing.
  void finite_difference(JointMotion& out) const;

 private:
  // Samples oldest first: 0, 1, 2.
  const JointVector& sample(int i) const { return q_[(head_ + i) % 3]; }
  double time(int i) const { return t_[(head_ + i) % 3]; }

  int joints_;
  int count_ = 0;
  int head_ = 0;  // index of the oldest sample once full
  JointVector q_[3];
  double t_[3] = {0, 0, 0};
};

}  // namespace nurbsd::kinematics
