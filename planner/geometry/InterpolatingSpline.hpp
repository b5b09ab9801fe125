#pragma once
// A B-spline through given points, as a Nurbs (all weights 1): global interpolation of Piegl & Tiller,
// The NURBS Book, section 9.2.1. Parameters are centripetal (u_k - u_(k-1) proportional to
// sqrt|Q_k - Q_(k-1)|, Lee 1989: no overshoot or cusp at sharp turns), knots by averaging (eq. 9.8),
// so n points give n control points and no end derivatives are imposed. Degree 3 from 4 points,
// lower with fewer (3 points: 2, 2 points: 1, a line).

#include <Eigen/Core>
#include <vector>

#include "planner/geometry/Nurbs.hpp"

namespace nurbsd::planner {

struct InterpolatingSpline {
  Nurbs curve;
  std::vector<double> parameters;  // curve(parameters[k]) == points[k]; 0 ... 1
};

// Throws std::invalid_argument for fewer than 2 points or two consecutive equal points.
InterpolatingSpline interpolate_points(const std::vector<Eigen::Vector3d>& points, int max_degree = 3);

}  // namespace nurbsd::planner
