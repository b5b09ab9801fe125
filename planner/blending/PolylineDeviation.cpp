#include "planner/blending/PolylineDeviation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace nurbsd::planner {

namespace {

struct Foot {
  double u = 0.0;
  double distance = std::numeric_limits<double>::infinity();
};

// Newton on (C(u) - p) . C'(u) = 0 from u inside [lo, hi]: the nearest curve point met on the way.
Foot foot_point(const Curve& curve, const Eigen::Vector3d& p, double u, double lo, double hi) {
  Foot best;
  for (int k = 0; k < 4; ++k) {  // starts within a fraction of a segment: quadratic convergence
    const CurveDerivatives d = curve.derivatives(u, 2);
    const Eigen::Vector3d r = d.point - p;
    const double distance = r.norm();
    if (distance < best.distance) best = {u, distance};
    const double slope = d.d1.squaredNorm() + r.dot(d.d2);
    if (!(slope > 0.0)) break;
    const double next = std::clamp(u - r.dot(d.d1) / slope, lo, hi);
    if (std::abs(next - u) <= 1e-12 * (hi - lo)) break;
    u = next;
  }
  return best;
}

double distance_to_segment(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double l2 = ab.squaredNorm();
  const double f = l2 > 0.0 ? std::clamp((x - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (a + f * ab - x).norm();
}

constexpr std::size_t neighbours = 8;  // segments searched on either side of the one a sample belongs to

}  // namespace

PolylineDeviation measure_polyline_deviation(const Curve& curve, std::span<const Eigen::Vector3d> points,
                                             std::span<const double> parameters, double spacing_mm) {
  const std::vector<double> breaks = curve.breakpoints();
  PolylineDeviation out;
  out.span_max_mm.assign(breaks.size() - 1, 0.0);
  out.foot_parameters.assign(parameters.begin(), parameters.end());
  const auto note = [&](double u, double distance) {
    const auto at = std::upper_bound(breaks.begin(), breaks.end(), u) - breaks.begin() - 1;
    const std::size_t span = std::clamp<std::ptrdiff_t>(at, 0, static_cast<std::ptrdiff_t>(out.span_max_mm.size()) - 1);
    out.span_max_mm[span] = std::max(out.span_max_mm[span], distance);
    out.max_mm = std::max(out.max_mm, distance);
  };
  const std::size_t n = points.size();
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const Eigen::Vector3d& a = points[k];
    const Eigen::Vector3d& b = points[k + 1];
    const double u0 = parameters[k];
    const double du = parameters[k + 1] - u0;
    // Noisy short segments zigzag: the nearest piece may lie a few segments away.
    const std::size_t first = k > neighbours ? k - neighbours : 0;
    const std::size_t end = std::min(k + neighbours + 1, n - 1);  // segments first .. end-1
    const double lo = parameters[first];
    const double hi = parameters[end];
    const int m = std::max(2, static_cast<int>(std::ceil((b - a).norm() / spacing_mm)));
    const int last = k + 2 == n ? m : m - 1;  // the next segment starts where this one ends
    for (int j = 0; j <= last; ++j) {
      const double t = static_cast<double>(j) / m;
      // The programmed segment to the curve...
      const Foot foot = foot_point(curve, a + t * (b - a), u0 + t * du, lo, hi);
      note(foot.u, foot.distance);
      if (j == 0) out.foot_parameters[k] = foot.u;
      // ...and the curve to the programmed segments nearby.
      const double u = u0 + t * du;
      const Eigen::Vector3d c = curve.point(u);
      double d = std::numeric_limits<double>::infinity();
      for (std::size_t i = first; i < end; ++i) d = std::min(d, distance_to_segment(c, points[i], points[i + 1]));
      note(u, d);
    }
  }
  // The ends are interpolated; a foot out of order keeps the old parameter.
  out.foot_parameters.front() = parameters.front();
  out.foot_parameters.back() = parameters.back();
  for (std::size_t k = 1; k + 1 < n; ++k)
    if (!(out.foot_parameters[k] > out.foot_parameters[k - 1] && out.foot_parameters[k] < parameters.back()))
      out.foot_parameters[k] = std::max(parameters[k], out.foot_parameters[k - 1]);
  for (std::size_t k = 1; k < n; ++k)
    if (!(out.foot_parameters[k] > out.foot_parameters[k - 1])) {
      out.foot_parameters.assign(parameters.begin(), parameters.end());
      break;
    }
  return out;
}

}  // namespace nurbsd::planner
