#include "planner/geometry/InnerCorners.hpp"

#include <cmath>

#include "planner/geometry/DerivativesBeside.hpp"

namespace nurbsd::planner {

namespace {

// The unit tangent at breakpoint u on the side toward `toward` (the neighbouring breakpoint): that side's
// piece one ulp in (a NURBS evaluates the span right of a knot at the knot itself), or further in where
// C'(u) = 0 (DerivativesBeside). Zero where there is no direction at all.
Eigen::Vector3d tangent_beside(const Curve& curve, double u, double toward) {
  const Eigen::Vector3d d1 = derivatives_beside(curve, std::nextafter(u, toward), toward, 0.0).d1;
  const double speed = d1.norm();
  return speed > 0.0 ? Eigen::Vector3d(d1 / speed) : Eigen::Vector3d::Zero();
}

}  // namespace

std::vector<double> inner_corners(const Curve& curve) {
  const std::vector<double> breaks = curve.breakpoints();
  std::vector<double> out;
  for (std::size_t k = 1; k + 1 < breaks.size(); ++k) {
    const Eigen::Vector3d before = tangent_beside(curve, breaks[k], breaks[k - 1]);
    const Eigen::Vector3d after = tangent_beside(curve, breaks[k], breaks[k + 1]);
    // Not a number (no direction on a side) is no licence to pass: a corner.
    if (!((after - before).norm() <= inner_corner_turn)) out.push_back(breaks[k]);
  }
  return out;
}

}  // namespace nurbsd::planner
