#include "planner/limits/ChordErrorLimit.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace nurbsd::planner {

namespace {
constexpr double infinity = std::numeric_limits<double>::infinity();
}  // namespace

ChordErrorLimit::ChordErrorLimit(double cycle_s, double tolerance_mm) : cycle_(cycle_s), tolerance_(tolerance_mm) {
  if (!(cycle_s > 0.0) || !std::isfinite(cycle_s)) throw std::invalid_argument("ChordErrorLimit: cycle time must be > 0 s");
  if (!(tolerance_mm > 0.0) || !std::isfinite(tolerance_mm))
    throw std::invalid_argument("ChordErrorLimit: chord tolerance must be > 0 mm");
}

double ChordErrorLimit::max_speed(double k) const {
  if (!(k > 0.0)) return infinity;
  const double radius = 1.0 / k;
  // A tolerance beyond the radius admits every chord up to the diameter.
  const double d = std::min(tolerance_, radius);
  const double step = std::min(std::numbers::pi / k, 2.0 * std::sqrt(d * (2.0 * radius - d)));
  return step / cycle_;
}

double ChordErrorLimit::max_curvature(double v) const {
  if (!(v > 0.0)) return infinity;
  const double step = v * cycle_;
  const double d = tolerance_;
  // A step shorter than 2d passes every radius down to L/2 (chord = diameter).
  if (step < 2.0 * d) return 2.0 / step;
  // L^2/4 <= d (2/k - d)  <=>  k <= 8 d / (L^2 + 4 d^2); and L <= pi/k.
  return std::min(8.0 * d / (step * step + 4.0 * d * d), std::numbers::pi / step);
}

}  // namespace nurbsd::planner
