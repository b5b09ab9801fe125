#pragma once
// The paper's five tool-frame interpolation modes ("Frame interpolation"): how the tool orientation
// moves from a motion's start to its target as the tool point travels along the path.

namespace nurbsd::planner {

enum class OrientationMode {
  fixed_orient,   // the orientation never changes
  z_pose,         // tilt Z onto the target Z about their common normal, spin about Z to align X/Y
  z_pose_no_spin,   // the tilt only: Z reaches the target Z, X/Y follow the tilt
  full_pose,      // one rotation about the screw axis from start to target
  x_tangent_pose,  // tool X along the path tangent, Z normal to the surface, roll interpolated
};

const char* to_string(OrientationMode mode);

}  // namespace nurbsd::planner
