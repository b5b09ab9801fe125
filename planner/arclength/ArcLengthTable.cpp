#include "planner/arclength/ArcLengthTable.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "planner/geometry/CurveFrame.hpp"
#include "planner/geometry/DerivativesBeside.hpp"
#include "planner/arclength/GaussLegendre.hpp"

namespace nurbsd::planner {
namespace {

// Largest curvature on [a, b]: a uniform scan, then golden-section refinement around the best sample.
double max_curvature_on(const Curve& curve, double a, double b) {
  constexpr int samples = 8;
  // The right end is taken just inside, so a curvature jump at a knot counts on both of its sides; either
  // end further in where C' vanishes (a repeated control point), whose curvature is rounding (DerivativesBeside).
  const double b_inside = parameter_beside(curve, b, a, 1e-10 * (b - a));
  a = parameter_beside(curve, a, b, 0.0);
  auto k_at = [&](double u) { return curvature(curve.derivatives(u, 2)); };
  int best = 0;
  double best_k = -1.0;
  for (int i = 0; i <= samples; ++i) {
    const double k = k_at(a + (b_inside - a) * i / samples);
    if (k > best_k) {
      best_k = k;
      best = i;
    }
  }
  double lo = a + (b_inside - a) * std::max(best - 1, 0) / samples;
  double hi = a + (b_inside - a) * std::min(best + 1, samples) / samples;
  constexpr double inv_phi = 0.61803398874989484820;
  double x1 = hi - inv_phi * (hi - lo);
  double x2 = lo + inv_phi * (hi - lo);
  double k1 = k_at(x1);
  double k2 = k_at(x2);
  for (int it = 0; it < 20; ++it) {  // bracket down to 7e-5 of its width; k is flat at its peak
    if (k1 > k2) {
      hi = x2;
      x2 = x1;
      k2 = k1;
      x1 = hi - inv_phi * (hi - lo);
      k1 = k_at(x1);
    } else {
      lo = x1;
      x1 = x2;
      k1 = k2;
      x2 = lo + inv_phi * (hi - lo);
      k2 = k_at(x2);
    }
  }
  return std::max({best_k, k1, k2});
}

}  // namespace

ArcLengthTable::ArcLengthTable(const Curve& curve, const Options& options) : curve_(&curve), options_(options) {
  if (!(options.tolerance > 0.0) || !std::isfinite(options.tolerance))
    throw std::invalid_argument("ArcLengthTable: tolerance must be a positive number of mm");
  if (!(options.max_interval_length > 0.0))
    throw std::invalid_argument("ArcLengthTable: max_interval_length must be > 0");
  const std::vector<double> breaks = curve.breakpoints();
  const double tolerance_per_u = options.tolerance / (curve.u_end() - curve.u_begin());
  for (std::size_t j = 0; j + 1 < breaks.size(); ++j)
    subdivide(breaks[j], breaks[j + 1], static_cast<int>(j), 0, tolerance_per_u,
              gauss_legendre<5>([this](double u) { return speed_at(u); }, breaks[j], breaks[j + 1]));
  span_count_ = breaks.size() - 1;
  double s = 0.0;
  for (auto& iv : intervals_) {  // subdivide stored the interval lengths in s1
    iv.s0 = s;
    s += iv.s1;
    iv.s1 = s;
  }
}

void ArcLengthTable::subdivide(double a, double b, int span, int depth, double tolerance_per_u, double g5) {
  auto speed = [this](double u) { return speed_at(u); };
  const double m = 0.5 * (a + b);
  const double g3 = gauss_legendre<3>(speed, a, b);
  const double g5_left = gauss_legendre<5>(speed, a, m);
  const double g5_right = gauss_legendre<5>(speed, m, b);
  const double g5_halves = g5_left + g5_right;
  const double allowed = tolerance_per_u * (b - a);
  if (std::abs(g3 - g5) <= allowed && std::abs(g5 - g5_halves) <= allowed &&
      g5_halves <= options_.max_interval_length) {
    intervals_.push_back({0.0, g5_halves, a, b, max_curvature_on(*curve_, a, b), span});
    return;
  }
  if (depth >= options_.max_depth || !(m > a && m < b))
    throw std::runtime_error(fmt::format(
        "ArcLengthTable: arc length on [{}, {}] does not converge to {} mm (is C'(u) zero there?)", a, b,
        options_.tolerance));
  subdivide(a, m, span, depth + 1, tolerance_per_u, g5_left);
  subdivide(m, b, span, depth + 1, tolerance_per_u, g5_right);
}

std::size_t ArcLengthTable::interval_at_u(double u) const {
  auto it = std::upper_bound(intervals_.begin(), intervals_.end(), u,
                             [](double x, const ArcLengthInterval& iv) { return x < iv.u0; });
  return it == intervals_.begin() ? 0 : static_cast<std::size_t>(it - intervals_.begin()) - 1;
}

std::size_t ArcLengthTable::interval_at_s(double s) const {
  auto it = std::upper_bound(intervals_.begin(), intervals_.end(), s,
                             [](double x, const ArcLengthInterval& iv) { return x < iv.s0; });
  return it == intervals_.begin() ? 0 : static_cast<std::size_t>(it - intervals_.begin()) - 1;
}

double ArcLengthTable::length_at(double u) const {
  if (u <= curve_->u_begin()) return 0.0;
  if (u >= curve_->u_end()) return length();
  const ArcLengthInterval& iv = intervals_[interval_at_u(u)];
  return iv.s0 + gauss_legendre<3>([this](double x) { return speed_at(x); }, iv.u0, u);
}

double ArcLengthTable::reference_length_at(double u) const {
  if (u <= curve_->u_begin()) return 0.0;
  if (u >= curve_->u_end()) return length();
  const ArcLengthInterval& iv = intervals_[interval_at_u(u)];
  constexpr int pieces = 4;
  double s = iv.s0;
  for (int i = 0; i < pieces; ++i)
    s += gauss_legendre<5>([this](double x) { return speed_at(x); }, iv.u0 + (u - iv.u0) * i / pieces,
                           iv.u0 + (u - iv.u0) * (i + 1) / pieces);
  return s;
}

double ArcLengthTable::max_curvature(double s_from, double s_to) const {
  double k = 0.0;
  for (std::size_t i = interval_at_s(s_from); i < intervals_.size() && intervals_[i].s0 <= s_to; ++i)
    k = std::max(k, intervals_[i].k_max);
  return k;
}

}  // namespace nurbsd::planner
