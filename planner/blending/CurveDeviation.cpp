#include "planner/blending/CurveDeviation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/limits/SampledMaximum.hpp"

namespace nurbsd::planner {

PieceDistance::PieceDistance(const CurvePiece& piece, int samples) : piece_(piece) {
  u_.reserve(samples + 1);
  points_.reserve(samples + 1);
  for (int i = 0; i <= samples; ++i) {
    const double u = i == samples ? piece.u1 : piece.u0 + (piece.u1 - piece.u0) * i / samples;
    u_.push_back(u);
    points_.push_back(piece.curve->point(u));
  }
}

double PieceDistance::operator()(const Eigen::Vector3d& p) const {
  std::size_t nearest = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const double d = (points_[i] - p).squaredNorm();
    if (d < best) best = d, nearest = i;
  }
  best = std::sqrt(best);
  const double lo = u_[nearest == 0 ? 0 : nearest - 1];
  const double hi = u_[std::min(nearest + 1, u_.size() - 1)];
  double u = u_[nearest];
  for (int k = 0; k < 8; ++k) {  // quadratic convergence from a sample within one spacing
    const CurveDerivatives d = piece_.curve->derivatives(u, 2);
    const Eigen::Vector3d r = d.point - p;
    const double slope = d.d1.squaredNorm() + r.dot(d.d2);
    if (!(slope > 0.0)) break;
    const double next = std::clamp(u - r.dot(d.d1) / slope, lo, hi);
    // The distance is stationary at the foot: a parameter error of 1e-9 of the spacing moves it ~1e-18.
    const bool settled = std::abs(next - u) <= 1e-9 * (hi - lo);
    u = next;
    if (settled) break;
  }
  return std::min(best, (piece_.curve->point(u) - p).norm());
}

namespace {

// Farthest any point of `from` lies from the union `to`.
double one_way(std::span<const CurvePiece> from, std::span<const CurvePiece> to, int samples) {
  std::vector<PieceDistance> targets;
  targets.reserve(to.size());
  for (const CurvePiece& piece : to) targets.emplace_back(piece, samples);
  double result = 0.0;
  for (const CurvePiece& piece : from) {
    const auto distance = [&](double u) {
      const Eigen::Vector3d p = piece.curve->point(u);
      double d = std::numeric_limits<double>::infinity();
      for (const PieceDistance& target : targets) d = std::min(d, target(p));
      return d;
    };
    result = std::max(result, sampled_maximum(distance, piece.u0, piece.u1, samples).value);
  }
  return result;
}

}  // namespace

double hausdorff_distance(std::span<const CurvePiece> a, std::span<const CurvePiece> b, int samples) {
  return std::max(one_way(a, b, samples), one_way(b, a, samples));
}

}  // namespace nurbsd::planner
