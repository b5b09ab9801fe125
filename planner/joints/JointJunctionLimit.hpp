#pragma once
// How fast a robot may pass a point where its joint path q(s) is not C1: a corner, a step in the
// tool's turn rate (a tangent join between moves whose orientations turn at different rates, under any
// $ORI_TYPE or orientation mode), the ends of a blend. Each joint's rate q'(s) steps there, so at path
// speed v its velocity jumps by v |dq'_i| between two setpoints; KinkSpeedLimit gives the speed at which
// that jump, with what the smooth motion on either side adds, keeps the joint's acceleration (and jerk,
// where the machine file sets one) by the sampled differences.

#include <span>

#include "kinematics/JointSpace.hpp"
#include "planner/limits/KinkSpeedLimit.hpp"

namespace nurbsd::planner {

// q'(s) and q''(s) at one end of a move (per mm, per mm^2), as JointSpeedLimit measures them.
struct JointRates {
  kinematics::JointVector dq, ddq;
};

// Largest path speed (mm/s; +inf where no joint's rate steps) from `in` (the end of one move) into
// `out` (the start of the next).
double joint_junction_speed_limit(const JointRates& in, const JointRates& out,
                                  std::span<const kinematics::JointLimit> joints, const KinkPath& path);

}  // namespace nurbsd::planner
