#pragma once
// The joints one setpoint asks of the machine: a joint move's (PTP) directly, at its fraction; else the
// inverse kinematics of its pose (its orientation, or `fixed` for a machine-fixed tool orientation),
// continuous with `seed`. Allocation-free: the setpoint writers and the dry run share it.

#include <Eigen/Geometry>

#include "kinematics/Kinematics.hpp"
#include "planner/trajectory/PathInterpolator.hpp"

namespace nurbsd::planner {

kinematics::IkResult setpoint_joints(const PathSetpoint& sp, const kinematics::Kinematics& kinematics, const Eigen::Quaterniond& fixed,
                              const kinematics::JointVector& seed, kinematics::JointVector& q);

// The tool pose a setpoint puts the machine in: the forward kinematics of q for a joint move, else its
// point with its orientation (or `fixed`).
Eigen::Isometry3d setpoint_pose(const PathSetpoint& sp, const kinematics::Kinematics& kinematics, const Eigen::Quaterniond& fixed,
                                const kinematics::JointVector& q);

}  // namespace nurbsd::planner
