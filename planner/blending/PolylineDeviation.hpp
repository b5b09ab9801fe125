#pragma once
// How far a curve fitted to a polyline lies from it, both ways: the farthest any programmed point or
// point of a programmed segment lies from the curve, and the farthest any point of the curve lies
// from the segments. Sampled densely (every segment and its curve piece at least every spacing_mm,
// at least twice); each distance is to a point actually found on the other side, so every value is
// an upper bound of the true distance at that sample. Planning side (allocates).

#include <Eigen/Core>
#include <span>
#include <vector>

#include "planner/geometry/Curve.hpp"

namespace nurbsd::planner {

struct PolylineDeviation {
  double max_mm = 0.0;
  // Per smooth span of the curve (between its breakpoints): the largest deviation found there.
  std::vector<double> span_max_mm;
  // Parameters of the points' nearest curve points, increasing: a better parametrisation for a refit.
  std::vector<double> foot_parameters;
};

// parameters[k]: where on the curve points[k] was fitted (increasing, first and last at the ends).
PolylineDeviation measure_polyline_deviation(const Curve& curve, std::span<const Eigen::Vector3d> points,
                                             std::span<const double> parameters, double spacing_mm);

}  // namespace nurbsd::planner
