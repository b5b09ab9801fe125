#pragma once
// A curve's derivatives beside a point: at u moved `hair` toward `toward` (a neighbouring breakpoint, or
// the curve's other end), by which a knot's two sides, a curve's ends and the ends of an arc-length
// interval are measured (the curvature step at a knot, a corner at a knot, the tangent where one curve meets
// the next, the curvature maxima). Where C'(u) vanishes there (a repeated control point: LinuxCNC's G5.2
// examples begin and end with one, and a G5.2 corner is one), what follows from C' is lost in rounding: the
// straight side of such a knot 300 mm from the origin (G54 on the gantry) showed a curvature of 9e13 /mm
// near the knot, and the speed limit from it stopped the machine there for good. There the point moves
// further in, tenfold at a time from 1e-6 up to 1e-1 of the way, until |C'| is at least 1e-2 of the
// chord's parametric speed over the way (|C(toward) - C(u)| / |toward - u|): the rounding then leaves
// about 1e-9 /mm of curvature and 1e-6 /mm^2 of its rate (3000 mm from the origin). Near such a point the
// arc length grows with the square of the parameter (or faster), so what is skipped is some 1e-4 of the
// way's length; where C'' x C''' != 0 the curvature grows without bound toward the point, and that
// stretch is not seen.

#include "planner/geometry/Curve.hpp"

namespace nurbsd::planner {

// hair >= 0, in the curve's parameter; 0: at u itself (as long as |C'(u)| passes). The parameter at which
// derivatives_beside evaluates: u + hair toward `toward` unless C' vanishes there.
double parameter_beside(const Curve& curve, double u, double toward, double hair);

inline CurveDerivatives derivatives_beside(const Curve& curve, double u, double toward, double hair) {
  return curve.derivatives(parameter_beside(curve, u, toward, hair), 3);
}

}  // namespace nurbsd::planner
