#pragma once
// Joint rates for a tool velocity: the Jacobian solved for the machine's Cartesian degrees of
// freedom (the linear rows for a gantry, all six for a robot). The planner uses it to see, ahead of
// interpolation, how fast each joint turns per unit path speed (dq/ds = J^-1 dx/ds) and where that
// becomes unbounded (a singularity on the path). Allocation-free.
#include "kinematics/Kinematics.hpp"

namespace nurbsd::kinematics {

using Twist = Eigen::Matrix<double, 6, 1>;  // linear (mm/s) then angular (rad/s), base frame

struct JointRatesResult {
  bool ok = false;               // false: the Jacobian has lost rank here (rates unbounded)
  double smallest_singular = 0;  // of the Jacobian rows used (linear rows in mm, angular in rad)
};

// For 3-DOF machines only twist's linear part counts; with more motors than axes (dual Y) the
// least-norm rates are returned, which keeps paired motors in step.
JointRatesResult joint_rates(const Kinematics& kinematics, const JointVector& q, const Twist& twist,
                             JointVector& rates, double min_singular = 1e-9);

// The joint that moves most in the null space of those rows at q: the one whose rate grows without
// bound where they lose rank (names the joint at a singularity).
int most_singular_joint(const Kinematics& kinematics, const JointVector& q);

}  // namespace nurbsd::kinematics
