#pragma once
// A joint-space move (KRL PTP): every joint from its start to its target, all synchronised, so each
// joint's progress is the same fraction f of its distance: q = start + f (target - start). The path
// planner runs it as a rest-to-rest segment of a virtual length L whose path fraction is f; L is chosen
// so that the path's speed and acceleration limits (V, A) map onto the slowest joint's:
//   L = max_i |dq_i| * max(V / v_i, A / a_i),  v_i, a_i the joint's limits times its share ($VEL_AXIS,
//   $ACC_AXIS), so |dq_i / L| V <= v_i and |dq_i / L| A <= a_i for every joint.
// The path's jerk maps to |dq_i / L| J per joint; joints have no jerk limit of their own here.

#include <array>
#include <span>

#include "kinematics/JointSpace.hpp"
#include "planner/limits/MotionLimits.hpp"

namespace nurbsd::planner {

struct JointMove {
  kinematics::JointVector start;   // rad / mm, as the kinematics
  kinematics::JointVector target;

  // Joint values at path fraction f in [0, 1] (clamped). Allocates nothing.
  void at(double fraction, kinematics::JointVector& q) const;
  // Largest |target - start| over the joints.
  double largest_step() const;
};

struct JointMoveInput {
  std::span<const kinematics::JointLimit> joints;
  std::array<double, kinematics::kMaxJoints> velocity_share{1, 1, 1, 1, 1, 1, 1, 1};  // (0, 1] of each joint's limit
  std::array<double, kinematics::kMaxJoints> accel_share{1, 1, 1, 1, 1, 1, 1, 1};
  MotionLimits path;
};

// The virtual length L above, mm. Throws std::invalid_argument when start and target differ in size
// from the joints, a share is outside (0, 1], or a joint that moves has no finite speed and acceleration limit.
double joint_move_length(const JointMove& move, const JointMoveInput& in);

}  // namespace nurbsd::planner
