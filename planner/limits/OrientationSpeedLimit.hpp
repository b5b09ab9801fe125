#pragma once
// The path speed an orientation speed limit allows: |omega| = angular_rate * v <= W, so v <= W / rate.
// Over one motion the bound is the smallest along it. The rate is sampled at the ends and middle of
// every arc-length interval (they are already fine where the curve bends) and each local maximum is
// refined by golden-section search, so the peak is found to the search's resolution, not a grid's.

#include <vector>

#include "planner/arclength/ArcLengthTable.hpp"
#include "planner/limits/PathSpeedLimit.hpp"
#include "planner/orientation/RotationalInterpolation.hpp"

namespace nurbsd::planner {

// Largest angular_rate (rad/mm) along the table's curve.
double max_angular_rate(const RotationalInterpolation& orientation, const ArcLengthTable& table);

// W / max_angular_rate, infinite when the orientation does not turn. Throws std::invalid_argument
// unless max_rad_s > 0.
double orientation_speed_limit(const RotationalInterpolation& orientation, const ArcLengthTable& table,
                               double max_rad_s);

// The same per interval of the table (as curve_speed_limits gives them), each interval's peak rate
// found by sampled_maximum over it; infinite where the orientation does not turn.
std::vector<SpeedLimitInterval> orientation_speed_limits(const RotationalInterpolation& orientation,
                                                         const ArcLengthTable& table, double max_rad_s);

}  // namespace nurbsd::planner
