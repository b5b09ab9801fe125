#pragma once
// Joint values, speeds and accelerations of one setpoint against the joints' limits: what the
// planner needs to reject a path or to stretch its time. Allocation-free; describe() is not.
#include <span>
#include <string>

#include "kinematics/JointMotionEstimator.hpp"

namespace nurbsd::kinematics {

struct JointLoad {
  // How much slower the motion must run here to keep every joint inside its speed and
  // acceleration limits: the time-stretch factor of Yang & Red's correction. Speeds scale with
  // 1/k and accelerations with 1/k^2 when time stretches by k, so
  // factor = max_i max(|v_i| / v_max_i, sqrt(|a_i| / a_max_i)); <= 1 means within limits.
  double factor = 0.0;
  int joint = -1;             // the joint that sets the factor
  bool by_acceleration = false;  // whether its acceleration (not speed) sets it
};

JointLoad joint_load(std::span<const JointLimit> limits, const JointMotion& motion);

// "joint 'joint_a4' needs 512.3 deg/s, limit 381 deg/s" for a load over 1.
std::string describe(const JointLoad& load, std::span<const JointLimit> limits, const JointMotion& motion);

}  // namespace nurbsd::kinematics
