#pragma once
// A cubic B-spline (a Nurbs, weights 1) approximating a polyline within a tolerance: least squares
// on chord-length parameters with the end points interpolated (Piegl & Tiller, The NURBS Book,
// 9.4.1), starting from knots every initial_span_mm and refined where the measured deviation
// (PolylineDeviation, both ways) is too large: a knot in the middle of each such span, and the
// points' parameters moved to their nearest curve points (Hoschek's parameter correction).
// Few knots over many points average out the rounding of the programmed points, so the curve is
// smooth where the polyline is only rounded. Planning side (allocates).

#include <Eigen/Core>
#include <optional>
#include <span>
#include <vector>

#include "planner/geometry/Nurbs.hpp"

namespace nurbsd::planner {

struct SplineFitOptions {
  double tolerance_mm = 0.005;
  // Unit direction the curve leaves points[0] in (a tangent join to the curve before it); empty: free.
  std::optional<Eigen::Vector3d> start_tangent;
  double initial_span_mm = 5.0;
  int max_rounds = 12;
  double sample_spacing_mm = 0.02;  // of the deviation measurement
};

struct SplineFit {
  Nurbs curve;
  std::vector<double> parameters;  // of the points, 0 ... 1
  double deviation_mm = 0.0;       // measured, <= the tolerance
};

// At least 3 points, consecutive ones distinct. Empty when no curve within the tolerance was found:
// within max_rounds, or with spans of at least 4 points (a span with fewer is not split again).
std::optional<SplineFit> fit_spline(std::span<const Eigen::Vector3d> points, const SplineFitOptions& options);

}  // namespace nurbsd::planner
