#pragma once
// Corners inside one curve: the breakpoints where its direction steps. A NURBS knot of multiplicity m
// leaves the curve C^(degree - m) there: m = degree - 1 is C1 with a step of the curvature (bounded by
// CurveSpeedLimit as a tangent join is), m = degree only C0 (a Fanuc G06.2 / LinuxCNC G6.2 double knot of
// a quadratic), a corner unless the two control-polygon legs that meet at its point line up. A knot where
// C'(u) = 0 on one side (a repeated control point: a LinuxCNC G5.2, whose knots are uniform, writes a
// corner so) can be one as well. The curvature on either side is finite (zero where those legs are straight),
// so the speed limits along the curve never see such a point: PathPlanner splits the move there
// (split_at_inner_corners) and passes it as the corner between two blocks.

#include <vector>

#include "planner/geometry/Curve.hpp"

namespace nurbsd::planner {

// The turn that makes a breakpoint a corner: |t_after - t_before| = 2 sin(theta/2), as
// junction_speed_limit tells a corner from a tangent join.
inline constexpr double inner_corner_turn = 1e-7;

// The interior breakpoints (increasing, neither end) where the unit tangents on the two sides differ by
// more than inner_corner_turn. A side with C'(u) = 0 at the breakpoint takes its direction a hair in.
std::vector<double> inner_corners(const Curve& curve);

}  // namespace nurbsd::planner
