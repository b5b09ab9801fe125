#include "planner/geometry/QuinticBezier.hpp"

#include <algorithm>

namespace nurbsd::planner {

QuinticBezier::QuinticBezier(const std::array<Eigen::Vector3d, 6>& control_points)
    : control_points_(control_points) {
  // power_[k] = C(5, k) * (k-th forward difference of the control points at 0).
  std::array<Eigen::Vector3d, 6> diff = control_points;
  constexpr std::array<double, 6> binomial{1, 5, 10, 10, 5, 1};
  for (int k = 0; k < 6; ++k) {
    power_[k] = binomial[k] * diff[0];
    for (int i = 0; i + k < 5; ++i) diff[i] = diff[i + 1] - diff[i];
  }
}

CurveDerivatives QuinticBezier::derivatives(double u, int order) const {
  u = std::clamp(u, 0.0, 1.0);
  CurveDerivatives d;
  const auto& a = power_;
  d.point = a[0] + u * (a[1] + u * (a[2] + u * (a[3] + u * (a[4] + u * a[5]))));
  if (order >= 1) d.d1 = a[1] + u * (2 * a[2] + u * (3 * a[3] + u * (4 * a[4] + u * 5 * a[5])));
  if (order >= 2) d.d2 = 2 * a[2] + u * (6 * a[3] + u * (12 * a[4] + u * 20 * a[5]));
  if (order >= 3) d.d3 = 6 * a[3] + u * (24 * a[4] + u * 60 * a[5]);
  return d;
}

Nurbs QuinticBezier::as_nurbs() const {
  return Nurbs(5, {control_points_.begin(), control_points_.end()}, {}, {0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1});
}

}  // namespace nurbsd::planner
