#pragma once
// Two-way distance between a curve and a polyline by plain dense sampling, for checking fits: the
// curve sampled evenly in its parameter, every polyline segment sampled as finely, each sample's
// distance to the nearest segment of the other side. Independent of planner/blending/PolylineDeviation (no
// Newton, no parameters, no span bookkeeping). Test-only.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

#include "planner/geometry/Curve.hpp"

namespace nurbsd::test {

inline double segment_distance(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double l2 = ab.squaredNorm();
  const double f = l2 > 0 ? std::clamp((x - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (a + f * ab - x).norm();
}

// samples_per_mm along both; the curve's own samples form the chords polyline points are measured
// against, so the result over-states the distance by at most the chords' sag. Both sides run in
// order along the path, so each sample is compared with a window of the other side around the
// nearest found for the sample before: a window can only miss a nearer piece, never invent one.
inline double polyline_distance(const planner::Curve& curve, std::span<const Eigen::Vector3d> points,
                                double samples_per_mm) {
  double length = 0, longest = 0;
  for (std::size_t k = 1; k < points.size(); ++k) {
    length += (points[k] - points[k - 1]).norm();
    longest = std::max(longest, (points[k] - points[k - 1]).norm());
  }
  const int n = std::max(100, static_cast<int>(std::ceil(length * samples_per_mm)));
  std::vector<Eigen::Vector3d> c(n + 1);
  for (int i = 0; i <= n; ++i) c[i] = curve.point(curve.u_begin() + (curve.u_end() - curve.u_begin()) * i / n);
  const std::size_t segments = points.size() - 1;
  const auto nearest = [](std::size_t& at, std::size_t count, std::size_t window, auto&& distance) {
    double d = 1e300;
    std::size_t best = at;
    for (std::size_t k = at > window ? at - window : 0; k < std::min(count, at + window + 1); ++k)
      if (const double dk = distance(k); dk < d) d = dk, best = k;
    at = best;
    return d;
  };
  double worst = 0;
  std::size_t at = 0;
  for (const Eigen::Vector3d& x : c)
    worst = std::max(worst, nearest(at, segments, 64, [&](std::size_t k) { return segment_distance(x, points[k], points[k + 1]); }));
  const std::size_t window = 2 * static_cast<std::size_t>(std::ceil(longest * samples_per_mm)) + 64;
  at = 0;
  for (std::size_t k = 1; k < points.size(); ++k) {
    const int m = std::max(2, static_cast<int>(std::ceil((points[k] - points[k - 1]).norm() * samples_per_mm)));
    for (int j = 0; j <= m; ++j) {
      const Eigen::Vector3d x = points[k - 1] + (points[k] - points[k - 1]) * (double(j) / m);
      worst = std::max(worst, nearest(at, c.size() - 1, window, [&](std::size_t i) { return segment_distance(x, c[i], c[i + 1]); }));
    }
  }
  return worst;
}

}  // namespace nurbsd::test
