#include "planner/arclength/ParameterPredictor.hpp"

#include <algorithm>
#include <stdexcept>

namespace nurbsd::planner {
namespace {

// Lagrange polynomial through (x[i], y[i]), i < n, at x: the extrapolation of eqs. 10/12 for
// uneven steps (the speed changes while accelerating).
double lagrange(const double* x, const double* y, int n, double at) {
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    double term = y[i];
    for (int j = 0; j < n; ++j)
      if (j != i) term *= (at - x[j]) / (x[i] - x[j]);
    sum += term;
  }
  return sum;
}

}  // namespace

ParameterPredictor::ParameterPredictor(const ArcLengthTable& table, const Options& options)
    : table_(&table), options_(options) {
  if (options.extrapolation_points != 3 && options.extrapolation_points != 4)
    throw std::invalid_argument("ParameterPredictor: extrapolation_points must be 3 or 4");
  const auto& ivs = table.intervals();
  span_first_.assign(table.span_count(), 0);
  span_last_.assign(table.span_count(), 0);
  for (std::size_t i = ivs.size(); i-- > 0;) span_first_[ivs[i].span] = i;
  for (std::size_t i = 0; i < ivs.size(); ++i) span_last_[ivs[i].span] = i;
}

double ParameterPredictor::predict_from_table(double s, std::size_t interval) const {
  const auto& ivs = table_->intervals();
  const int span = ivs[interval].span;
  // Nodes first..last+1 of this span: node k is (s0, u0) of interval k, the last one (s1, u1) of the last.
  const std::size_t first = span_first_[span];
  const std::size_t end_node = span_last_[span] + 1;
  const std::size_t nodes = std::min<std::size_t>(4, end_node - first + 1);
  std::size_t lo = interval > first ? interval - 1 : first;
  lo = std::min(lo, end_node + 1 - nodes);
  std::array<double, 4> xs{};
  std::array<double, 4> ys{};
  for (std::size_t k = 0; k < nodes; ++k) {
    const std::size_t node = lo + k;
    xs[k] = node <= span_last_[span] ? ivs[node].s0 : ivs[node - 1].s1;
    ys[k] = node <= span_last_[span] ? ivs[node].u0 : ivs[node - 1].u1;
  }
  return lagrange(xs.data(), ys.data(), static_cast<int>(nodes), s);
}

void ParameterPredictor::remember(double s, double u) {
  if (count_ == 4) {
    std::copy(s_.begin() + 1, s_.end(), s_.begin());
    std::copy(u_.begin() + 1, u_.end(), u_.begin());
    count_ = 3;
  }
  s_[count_] = s;
  u_[count_] = u;
  ++count_;
}

ParameterStep ParameterPredictor::next(double s) {
  const Curve& curve = table_->curve();
  s = std::clamp(s, 0.0, table_->length());
  if (count_ > 0 && s == s_[count_ - 1]) return {u_[count_ - 1], u_[count_ - 1], 0.0};
  if (count_ > 0 && s < s_[count_ - 1]) count_ = 0;

  const std::size_t interval = table_->interval_at_s(s);
  const auto& ivs = table_->intervals();
  const int span = ivs[interval].span;
  const double span_u0 = ivs[span_first_[span]].u0;
  const double span_u1 = ivs[span_last_[span]].u1;
  if (span != span_ || count_ == 0) {
    // History from another smooth span would extrapolate across a kink of u(s); restart at its start.
    count_ = 0;
    span_ = span;
    remember(ivs[span_first_[span]].s0, span_u0);
    if (s == s_[0]) return {span_u0, span_u0, 0.0};
  }
  if (s >= table_->length()) {
    remember(s, curve.u_end());
    return {curve.u_end(), curve.u_end(), 0.0};
  }

  // Extrapolation error grows with the node spacing: extrapolate the history while its steps are finer
  // than the table's nodes here, otherwise interpolate the table (long steps at a low cycle rate).
  const int n = std::min(count_, options_.extrapolation_points);
  const double history_spacing = n >= 3 ? s - s_[count_ - n] : 0.0;
  const double table_spacing = ivs[interval].s1 - ivs[interval].s0;
  double u = n >= 3 && history_spacing <= table_spacing
                 ? lagrange(s_.data() + (count_ - n), u_.data() + (count_ - n), n, s)
                 : predict_from_table(s, interval);
  u = std::clamp(u, span_u0, span_u1);

  const CurveDerivatives d = curve.derivatives(u, 2);
  ParameterStep step;
  step.u_predicted = u;
  const double s1 = d.d1.norm();  // ds/du
  const double ds = s - table_->length_at(u);
  step.predicted_length_error = ds;
  double du = s1 > 0.0 ? ds / s1 : 0.0;  // first order (eq. 18)
  if (options_.correction == CorrectionOrder::second) {
    // Second order (eq. 21): the root of ds = s1 du + s2 du^2 / 2 nearest zero, in the form free of
    // cancellation; unlike its series it holds where C'(u) is (near) zero, at a repeated control
    // point, where s(u) is quadratic (there d2s/du2 = |C''|).
    const double s2 = s1 > 0.0 ? d.d1.dot(d.d2) / s1 : d.d2.norm();
    const double disc = s1 * s1 + 2.0 * s2 * ds;
    if (disc >= 0.0 && s1 + std::sqrt(disc) > 0.0) du = 2.0 * ds / (s1 + std::sqrt(disc));
  }
  // u(s) is increasing, so u lies in the parameter range of the table interval that holds s.
  step.u = std::clamp(u + du, std::max(span_u0, ivs[interval].u0), std::min(span_u1, ivs[interval].u1));
  remember(s, step.u);
  return step;
}

}  // namespace nurbsd::planner
