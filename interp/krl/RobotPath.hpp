#pragma once
// The Cartesian geometry of a robot block as planner curves, each with the tool orientation at its
// start and target, for the planner's builder (G-code has its own). Positions stay in $BASE for the
// tool frame $TOOL, as in the block. Orientations are of the tool frame the paper's modes speak of,
// whose Z is the tool's working direction: KUKA's tool X, so R = R_kuka * Rot(y, 90 deg)
// (kuka_tool_z_frame). On the KR6 with $TOOL = $NULLFRAME that frame is the URDF's tool0.
//   LIN: a Line; to the point where the tool stands, a segment without a curve (a turn on the spot).
//   CIRC: the arc through start, aux and target (CA: turned by that angle instead).
//   SPLINE: each run of SPL points one interpolating cubic (planner::interpolate_points) from the
//   current position, SLIN a Line, SCIRC an arc; the orientation goes to each segment's last point
//   (orientations of points inside an SPL run are not interpolated through).
//   NURBS: the curve as given. PTP and WAIT give no segment (PTP is a joint-space move).

#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "interp/ProgramError.hpp"
#include "interp/krl/RobotBlock.hpp"
#include "planner/geometry/Curve.hpp"

namespace nurbsd::interp::krl {

// R_kuka * Rot(y, 90 deg): Z along KUKA's tool X.
Eigen::Quaterniond kuka_tool_z_frame(const Eigen::Matrix3d& kuka_rotation);

struct RobotSegment {
  std::unique_ptr<const planner::Curve> curve;  // null: the tool point stays, the orientation turns
  Eigen::Quaterniond start_orientation = Eigen::Quaterniond::Identity();
  Eigen::Quaterniond target_orientation = Eigen::Quaterniond::Identity();
  SourceLocation source;
};

// start: the tool pose (in $BASE, KUKA's tool axes) where the block begins. Throws ProgramError at the block for a
// circle whose three points are in line, and for spline points that repeat.
std::vector<RobotSegment> robot_segments(const RobotBlock& block, const Eigen::Isometry3d& start);

}  // namespace nurbsd::interp::krl
