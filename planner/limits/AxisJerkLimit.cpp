#include "planner/limits/AxisJerkLimit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/geometry/DerivativesBeside.hpp"

namespace nurbsd::planner {

ArcLengthDerivatives arc_length_derivatives(const CurveDerivatives& d) {
  // C_u = sigma x', C_uu = sigma^2 x'' + sigma_u x', C_uuu = sigma^3 x''' + 3 sigma sigma_u x'' + sigma_uu x',
  // sigma = |C_u| = ds/du.
  const double sigma = d.d1.norm();
  ArcLengthDerivatives a;
  a.tangent = d.d1 / sigma;
  const double sigma_u = a.tangent.dot(d.d2);
  const double sigma_uu = (d.d2.squaredNorm() + d.d1.dot(d.d3)) / sigma - sigma_u * sigma_u / sigma;
  a.curvature = (d.d2 - sigma_u * a.tangent) / (sigma * sigma);
  a.curvature_rate = (d.d3 - 3.0 * sigma * sigma_u * a.curvature - sigma_uu * a.tangent) / (sigma * sigma * sigma);
  return a;
}

double axis_jerk_speed_limit(const AxisJerkShare& share, double path_accel, double path_jerk, double axis_jerk) {
  const double inf = std::numeric_limits<double>::infinity();
  if (!std::isfinite(axis_jerk)) return inf;
  const double rest = axis_jerk - share.tangent * path_jerk;
  if (!(rest > 0.0)) return 0.0;
  const double c1 = 3.0 * share.curvature * path_accel, c3 = share.curvature_rate;
  if (!(c3 > 0.0)) return c1 > 0.0 ? rest / c1 : inf;
  if (!(c1 > 0.0)) return std::cbrt(rest / c3);
  // v^3 + p v = q with p, q > 0: the trigonometric (hyperbolic) form of Cardano's root, free of
  // the cancellation of the two cube roots when p is large.
  const double p = c1 / c3, q = rest / c3;
  const double m = std::sqrt(p / 3.0);
  return 2.0 * m * std::sinh(std::asinh(1.5 * q / (p * m)) / 3.0);
}

double axis_jerk_speed_limit(const Curve& curve, const ArcLengthInterval& in, const MotionLimits& limits) {
  double v = std::numeric_limits<double>::infinity();
  if (std::none_of(limits.axes.begin(), limits.axes.end(), [](const AxisLimit& a) { return std::isfinite(a.max_jerk); }))
    return v;
  constexpr double max_turn = 0.01;  // rad per piece
  const double turn = in.k_max * (in.s1 - in.s0);
  const int pieces = std::clamp(static_cast<int>(std::ceil(turn / max_turn)), 4, 256);
  // Not at an end where C' vanishes (a repeated control point): its derivatives in arc length are rounding.
  const double u0 = parameter_beside(curve, in.u0, in.u1, 0.0), u1 = parameter_beside(curve, in.u1, in.u0, 0.0);
  const double du = (u1 - u0) / pieces;
  CurveDerivatives d = curve.derivatives(u0, 3);
  ArcLengthDerivatives a = arc_length_derivatives(d);
  double sigma_a = d.d1.norm();
  for (int j = 1; j <= pieces; ++j) {
    const CurveDerivatives e = curve.derivatives(j == pieces ? u1 : u0 + du * j, 3);
    const ArcLengthDerivatives b = arc_length_derivatives(e);
    const double sigma_b = e.d1.norm();
    const double h = std::max(sigma_a, sigma_b) * du;  // arc length of the piece, from above
    for (std::size_t i = 0; i < 3; ++i) {
      const double jerk = limits.axes[i].max_jerk;
      if (!std::isfinite(jerk)) continue;
      const auto k = static_cast<Eigen::Index>(i);
      AxisJerkShare share;
      share.curvature_rate = std::max(std::abs(a.curvature_rate[k]), std::abs(b.curvature_rate[k])) +
                             std::abs(b.curvature_rate[k] - a.curvature_rate[k]);
      share.curvature = 0.5 * (std::abs(a.curvature[k]) + std::abs(b.curvature[k])) + 0.5 * share.curvature_rate * h;
      share.tangent = std::min(1.0, std::max(std::abs(a.tangent[k]), std::abs(b.tangent[k])) +
                                        share.curvature_rate * h * h / 8.0);
      v = std::min(v, axis_jerk_speed_limit(share, limits.max_accel_mm_s2, limits.max_jerk_mm_s3, jerk));
    }
    a = b;
    sigma_a = sigma_b;
  }
  return v;
}

}  // namespace nurbsd::planner
