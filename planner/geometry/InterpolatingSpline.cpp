#include "planner/geometry/InterpolatingSpline.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "planner/geometry/BSplineBasis.hpp"

namespace nurbsd::planner {

InterpolatingSpline interpolate_points(const std::vector<Eigen::Vector3d>& points, int max_degree) {
  const int count = static_cast<int>(points.size());
  if (count < 2) throw std::invalid_argument("interpolating spline: needs at least 2 points");
  const int p = std::min(max_degree, count - 1);

  std::vector<double> u(count, 0.0);
  double total = 0.0;
  for (int k = 1; k < count; ++k) {
    const double chord = (points[k] - points[k - 1]).norm();
    if (!(chord > 0.0))
      throw std::invalid_argument("interpolating spline: points " + std::to_string(k) + " and " +
                                  std::to_string(k + 1) + " are equal");
    total += std::sqrt(chord);
    u[k] = total;
  }
  for (double& v : u) v /= total;
  u.back() = 1.0;

  std::vector<double> knots(count + p + 1, 0.0);
  std::fill(knots.end() - (p + 1), knots.end(), 1.0);
  for (int j = 1; j < count - p; ++j) {
    double sum = 0.0;
    for (int i = j; i < j + p; ++i) sum += u[i];
    knots[j + p] = sum / p;
  }

  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(count, count);
  for (int k = 0; k < count; ++k) {
    // The span holding u[k]; the last point sits on the last non-empty span.
    int span = p;
    while (span < count - 1 && knots[span + 1] <= u[k]) ++span;
    std::vector<double> n(p + 1);
    bspline_basis(knots, span, u[k], p, n);
    for (int j = 0; j <= p; ++j) a(k, span - p + j) = n[j];
  }
  Eigen::MatrixXd q(count, 3);
  for (int k = 0; k < count; ++k) q.row(k) = points[k].transpose();
  const Eigen::MatrixXd c = a.partialPivLu().solve(q);

  std::vector<Eigen::Vector3d> control(count);
  for (int k = 0; k < count; ++k) control[k] = c.row(k).transpose();
  return {Nurbs(p, std::move(control), {}, std::move(knots)), std::move(u)};
}

}  // namespace nurbsd::planner
