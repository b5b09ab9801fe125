#pragma once
// How fast the path may pass from one curve into the next, until corners get a true blend.
// A tangent join (directions within 1e-7 rad) is limited only where the curvature steps (a line
// into an arc): v^2 |d(k n)_i| / T, the jerk of that step on axis i, within what the path's own
// jerk leaves of J_i. At a corner the velocity turns by v |dT| in one cycle; the corner is passed
// at the largest speed for which that kink keeps, per axis, the acceleration within A_i by the
// setpoints' second differences, and the jerk within J_i by their third (KinkSpeedLimit: the step
// v_hi |dT_i| / T next to what the path's acceleration and the curvature on either side add, v_hi =
// v + A T; and sqrt(A_i l / |dT_i|) when many short segments turn within one cycle, l the shorter
// segment; the axis's jerk share where the next kink may lie within the three cycles of one third
// difference, l < 3 v_hi T), the kink's jerk within the path jerk (J T^2 / |dT|, for segments longer
// than one cycle's step at full feed), and the chord cutting the corner within the tolerance (v_hi <= 2 d /
// (T sin(theta/2))). A corner that would have to be passed slower than one cycle of full path
// acceleration (A T) is a stop: for the default machine that is every corner beyond ~2 deg, at
// 33.3 Hz every corner beyond a fraction of a degree. The lookahead makes it a true stop (a
// setpoint at rest on the corner: LookaheadLimits::cycle_s).

#include "planner/arclength/ArcLengthTable.hpp"
#include "planner/limits/AxisJerkLimit.hpp"
#include "planner/limits/MotionLimits.hpp"

namespace nurbsd::planner {

// Where the curvature k n steps from in to out along a tangent path (a line into an arc, a knot of a
// quadratic NURBS): the speed that keeps each axis's jerk by the third differences (+inf for axes
// without a jerk limit).
double curvature_step_speed_limit(const ArcLengthDerivatives& in, const ArcLengthDerivatives& out, const MotionLimits& limits);

// Speed limit (mm/s, +inf for a tangent join without a curvature step) where `from` ends and `to` begins.
double junction_speed_limit(const ArcLengthTable& from, const ArcLengthTable& to, const MotionLimits& limits);

}  // namespace nurbsd::planner
