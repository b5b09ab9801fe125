#include "planner/blending/CornerBlend.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "planner/blending/CurveDeviation.hpp"
#include "planner/geometry/CurveFrame.hpp"
#include "planner/arclength/ExactParameterSolver.hpp"
#include "planner/geometry/QuinticBezier.hpp"
#include "planner/limits/SampledMaximum.hpp"

namespace nurbsd::planner {
namespace {

// k N = ((C' x C'') x C') / |C'|^4.
Eigen::Vector3d curvature_vector(const CurveDerivatives& d) {
  const double speed2 = d.d1.squaredNorm();
  return d.d1.cross(d.d2).cross(d.d1) / (speed2 * speed2);
}

QuinticBezier quintic_between(const CurveDerivatives& a, const CurveDerivatives& b, double L,
                              const CornerBlend::LegSpacing& spacing) {
  const Eigen::Vector3d t0 = a.d1.normalized();
  const Eigen::Vector3d t5 = b.d1.normalized();
  const double near = (1.0 - spacing.q1) * L;
  const double far = (1.0 - spacing.q2) * L;
  const double bend = 1.25 * near * near;  // a^2 / 20 with a = 5 near
  return QuinticBezier({a.point, a.point + near * t0, a.point + far * t0 + bend * curvature_vector(a),
                        b.point - far * t5 + bend * curvature_vector(b), b.point - near * t5, b.point});
}

// Offline optimum of the peak curvature at a given deviation, every 15 deg from 0 to 180.
constexpr std::array<double, 13> optimal_q1{0.82, 0.82, 0.82, 0.82, 0.82, 0.82, 0.82, 0.84, 0.85, 0.91, 0.93, 0.95, 0.95};
constexpr std::array<double, 13> optimal_q2{0.27, 0.27, 0.28, 0.30, 0.32, 0.35, 0.39, 0.44, 0.50, 0.59, 0.69, 0.82, 0.91};

struct Attempt {
  double L = 0.0;
  double u_a = 0.0;
  double u_b = 0.0;
  std::optional<QuinticBezier> blend;
  double deviation = 0.0;
};

}  // namespace

CornerBlend::CornerBlend(const Options& options) : options_(options) {
  const Options& o = options_;
  if (!(o.tolerance > 0.0) || !std::isfinite(o.tolerance))
    throw std::invalid_argument(fmt::format("CornerBlend: tolerance {} mm must be > 0", o.tolerance));
  if (!(o.max_trim_fraction > 0.0 && o.max_trim_fraction <= 0.5))
    throw std::invalid_argument(
        fmt::format("CornerBlend: max_trim_fraction {} must be in (0, 0.5] so blends never overlap", o.max_trim_fraction));
  if (!(o.tangent_angle >= 0.0 && o.tangent_angle < o.reversal_angle && o.reversal_angle <= std::numbers::pi))
    throw std::invalid_argument(fmt::format("CornerBlend: need 0 <= tangent_angle ({}) < reversal_angle ({}) <= pi",
                                            o.tangent_angle, o.reversal_angle));
  if (!(o.join_tolerance >= 0.0)) throw std::invalid_argument("CornerBlend: join_tolerance must be >= 0");
  if (o.samples < 2) throw std::invalid_argument(fmt::format("CornerBlend: samples {} must be >= 2", o.samples));
  if (o.max_iterations < 1) throw std::invalid_argument("CornerBlend: max_iterations must be >= 1");
}

CornerBlend::LegSpacing CornerBlend::leg_spacing(double angle) {
  const double x = std::clamp(angle / (std::numbers::pi / 12.0), 0.0, 12.0);
  const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(x), 11);
  const double f = x - static_cast<double>(i);
  return {optimal_q1[i] + f * (optimal_q1[i + 1] - optimal_q1[i]), optimal_q2[i] + f * (optimal_q2[i + 1] - optimal_q2[i])};
}

CornerBlendResult CornerBlend::calculate(const ArcLengthTable& from, const ArcLengthTable& to) const {
  const Curve& first = from.curve();
  const Curve& second = to.curve();
  const CurveDerivatives end = first.derivatives(first.u_end(), 1);
  const CurveDerivatives start = second.derivatives(second.u_begin(), 1);
  const double gap = (end.point - start.point).norm();
  if (!(gap <= options_.join_tolerance))
    throw std::invalid_argument(fmt::format("CornerBlend: the curves do not meet: {} mm apart (join tolerance {} mm)",
                                            gap, options_.join_tolerance));

  CornerBlendResult result;
  const Eigen::Vector3d t_in = end.d1.normalized();
  const Eigen::Vector3d t_out = start.d1.normalized();
  result.angle = std::atan2(t_in.cross(t_out).norm(), t_in.dot(t_out));
  result.u_a = first.u_end();
  result.u_b = second.u_begin();
  if (result.angle <= options_.tangent_angle) return result;
  if (result.angle >= options_.reversal_angle) {
    result.kind = CornerKind::stop;
    return result;
  }

  const double P = options_.tolerance;
  const double L_max = options_.max_trim_fraction * std::min(from.length(), to.length());
  const LegSpacing spacing = leg_spacing(result.angle);
  const ExactParameterSolver first_u(from);
  const ExactParameterSolver second_u(to);
  const auto attempt = [&](double L) {
    Attempt a;
    a.L = L;
    a.u_a = first_u.solve(from.length() - L);
    a.u_b = second_u.solve(L);
    a.blend = quintic_between(first.derivatives(a.u_a, 2), second.derivatives(a.u_b, 2), L, spacing);
    const std::array<CurvePiece, 1> blend{CurvePiece{&*a.blend, 0.0, 1.0}};
    const std::array<CurvePiece, 2> corner{CurvePiece{&first, a.u_a, first.u_end()},
                                           CurvePiece{&second, second.u_begin(), a.u_b}};
    a.deviation = hausdorff_distance(blend, corner, options_.samples);
    return a;
  };

  // Between lines the midpoint formula gives L exactly; on curves it is the first guess of the search.
  const double midpoint_factor = (1.0 + 5.0 * spacing.q1 + 10.0 * spacing.q2) / 16.0;
  const double L_lines = P * (1.0 - 1e-9) / (midpoint_factor * std::sin(result.angle / 2.0));
  double L = std::min(L_lines, L_max);
  double lo = 0.0;    // largest L known within tolerance
  double hi = L_max;  // smallest L known beyond it (L_max until one is)
  std::optional<Attempt> best;
  for (int i = 0; i < options_.max_iterations; ++i) {
    Attempt a = attempt(L);
    const double deviation = a.deviation;
    if (deviation <= P) {
      lo = L;
      const bool done = deviation >= 0.99 * P || L >= L_max;
      best = std::move(a);
      if (done) break;
    } else {
      hi = L;
    }
    // The deviation grows about linearly with L: aim a little inside the tolerance, stay in the bracket
    // (L_max itself is in it while nothing beyond the tolerance is known).
    double next = std::min(L * 0.995 * P / deviation, L_max);
    const bool in_bracket = next > lo && (next < hi || (next == L_max && hi == L_max));
    if (!in_bracket) next = 0.5 * (lo + hi);
    L = next;
  }
  if (!best) {
    result.kind = CornerKind::stop;  // no blend within tolerance was found: do not cut the corner
    return result;
  }
  result.kind = CornerKind::blended;
  result.u_a = best->u_a;
  result.u_b = best->u_b;
  result.trim_a = best->L;
  result.trim_b = best->L;
  result.deviation = best->deviation;
  const QuinticBezier& blend = *best->blend;
  result.max_curvature =
      sampled_maximum([&](double t) { return curvature(blend.derivatives(t, 2)); }, 0.0, 1.0, options_.samples).value;
  result.blend = blend.as_nurbs();
  return result;
}

}  // namespace nurbsd::planner
