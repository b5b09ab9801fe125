#pragma once
// How fast a curve may be run so that no machine axis exceeds its own jerk. With s the arc length
// and ' the derivative by s, the point is x(s(t)), x' = t (unit tangent), x'' = k n, and
//   d^3 x_i / dt^3 = t_i s''' + 3 (k n)_i s' s'' + (k n)'_i s'^3.
// The lookahead keeps |s'''| <= J and |s''| <= A everywhere, at any speed up to the limit, so the
// axis stays within J_i wherever s' <= v and
//   |t_i| J + 3 |(k n)_i| A v + |(k n)'_i| v^3 <= J_i,
// a cubic in v that only grows: its one positive root is the speed limit. The first term alone is
// a line's (all of J along an axis), which is why check_limits asks J < J_i: some jerk is left
// for the turning terms, and a curve always gets a speed above 0.

#include <Eigen/Core>

#include "planner/arclength/ArcLengthTable.hpp"
#include "planner/geometry/Curve.hpp"
#include "planner/limits/MotionLimits.hpp"

namespace nurbsd::planner {

// The derivatives of a curve's point by arc length at one parameter: t, k n and (k n)'.
struct ArcLengthDerivatives {
  Eigen::Vector3d tangent = Eigen::Vector3d::Zero();
  Eigen::Vector3d curvature = Eigen::Vector3d::Zero();       // k n, 1/mm
  Eigen::Vector3d curvature_rate = Eigen::Vector3d::Zero();  // (k n)', 1/mm^2
};

// From C', C'', C''' by u (order 3); undefined where C'(u) = 0.
ArcLengthDerivatives arc_length_derivatives(const CurveDerivatives& d);

// One axis's share of a stretch of path: the largest |t_i|, |(k n)_i| and |(k n)'_i| on it.
struct AxisJerkShare {
  double tangent = 0.0;
  double curvature = 0.0;
  double curvature_rate = 0.0;
};

// The largest speed v (mm/s) with |t_i| J + 3 |(k n)_i| A v + |(k n)'_i| v^3 <= J_i; +inf when
// nothing turns. Requires share.tangent * path_jerk < axis_jerk (else 0: the axis cannot follow).
double axis_jerk_speed_limit(const AxisJerkShare& share, double path_accel, double path_jerk, double axis_jerk);

// The smallest of those limits over one interval of a curve's table, for every axis with a finite
// jerk (+inf when none has one). The interval is cut into pieces that turn by at most ~0.01 rad
// (at least 4, at most 256), each bounded from its two ends: |t_i| by the larger end plus
// max|(k n)'_i| h^2 / 8, |(k n)_i| by the mean of the ends plus max|(k n)'_i| h / 2 (slope bounds),
// and |(k n)'_i| by the larger end plus the change between them. limits must pass check_limits.
double axis_jerk_speed_limit(const Curve& curve, const ArcLengthInterval& interval, const MotionLimits& limits);

}  // namespace nurbsd::planner
