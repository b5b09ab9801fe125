#pragma once
// The speed limit over each interval of a curve's arc-length table, the piecewise-constant limit
// the lookahead plans against. Per interval, the smallest of:
//  - the chord-error limit (paper's theorem) for the cycle and tolerance at the interval's k_max;
//  - the centripetal limit sqrt(A_n/k), A_n the normal acceleration that leaves every axis within
//    its own limit while the path also accelerates at its full rate along the tangent;
//  - the jerk of turning at constant speed, v^3 k^2 <= J;
//  - each axis's jerk with the path at its full jerk and acceleration (AxisJerkLimit);
//  - each axis's velocity limit over the largest share of the tangent along that axis.

#include <vector>

#include "planner/arclength/ArcLengthTable.hpp"
#include "planner/limits/MotionLimits.hpp"
#include "planner/limits/PathSpeedLimit.hpp"

namespace nurbsd::planner {

// One entry per table interval (s_end from the curve's start; the last ends at its length).
// limits must pass check_limits.
std::vector<SpeedLimitInterval> curve_speed_limits(const ArcLengthTable& table, const MotionLimits& limits);

}  // namespace nurbsd::planner
