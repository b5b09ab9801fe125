#pragma once
// Everything that bounds the path speed over one move, per interval of its arc-length table: the
// curve's own limits (CurveSpeedLimit), the orientation speed for a move that carries its
// orientation (OrientationSpeedLimit: the machine's limit and the program's, the smaller), and the
// joints' (JointSpeedLimit) on a machine whose kinematics the planner was given.

#include <vector>

#include "planner/joints/JointSpeedLimit.hpp"
#include "planner/limits/MotionLimits.hpp"
#include "planner/limits/PathSpeedLimit.hpp"
#include "planner/arclength/ArcLengthTable.hpp"
#include "planner/orientation/RotationalInterpolation.hpp"

namespace nurbsd::planner {

// program_max_orientation_rad_s: the move's own limit ($VEL.ORI1), +inf for none. joints: null for
// no joint limits. Throws PathError (from joints) for a move the machine cannot follow.
// table: the move's (or a coarser one of the same curve); orientation: its own, null for the fixed one;
// line: its program line, for the PathError. turn_on_spot: PathItem::turn_on_spot.
std::vector<SpeedLimitInterval> move_speed_limits(const ArcLengthTable& table, const RotationalInterpolation* orientation,
                                                  int line, const MotionLimits& limits,
                                                  double program_max_orientation_rad_s, JointSpeedLimit* joints,
                                                  bool turn_on_spot = false);

}  // namespace nurbsd::planner
