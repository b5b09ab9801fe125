#include "planner/limits/KinkSpeedLimit.hpp"

#include <algorithm>
#include <cmath>

namespace nurbsd::planner {

namespace {

// Largest w >= 0 with a w^2 + b w <= c (a, b >= 0); 0 when c < 0.
double quadratic_bound(double a, double b, double c) {
  if (!(c > 0.0)) return 0.0;
  if (a <= 0.0) return b > 0.0 ? c / b : std::numeric_limits<double>::infinity();
  return 2.0 * c / (b + std::sqrt(b * b + 4.0 * a * c));  // the positive root, without cancellation
}

}  // namespace

double kink_speed_limit(const CoordinateKink& k, double max_accel, double max_jerk, const KinkPath& path) {
  const double inf = std::numeric_limits<double>::infinity();
  if (std::isnan(k.step) || std::isnan(k.rate) || std::isnan(k.curvature)) return 0.0;  // unknown: a stop
  if (!(k.step > 0.0)) return inf;
  const double t = path.cycle_s;
  double w = inf;  // v_hi
  if (std::isfinite(max_accel)) w = std::min(w, quadratic_bound(k.curvature, k.step / t, max_accel - k.rate * path.accel));
  if (std::isfinite(max_jerk)) {
    const double smooth = 3.0 * k.curvature * path.accel, rest = max_jerk - k.rate * path.jerk;
    double alone = quadratic_bound(0.0, k.step / (t * t) + smooth, rest);
    // Above `edge` another kink may share the span of a third difference: this one keeps its share.
    const double edge = k.spacing / (3.0 * t);
    if (alone > edge) alone = std::max(edge, quadratic_bound(6.0 * k.step / (t * k.spacing), smooth, rest));
    w = std::min(w, alone);
  }
  return std::max(0.0, w - path.accel * t);
}

}  // namespace nurbsd::planner
