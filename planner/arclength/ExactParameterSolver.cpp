#include "planner/arclength/ExactParameterSolver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace nurbsd::planner {

double ExactParameterSolver::solve(double s) const {
  const Curve& curve = table_->curve();
  if (s <= 0.0) return curve.u_begin();
  if (s >= table_->length()) return curve.u_end();
  const ArcLengthInterval& iv = table_->intervals()[table_->interval_at_s(s)];
  double lo = iv.u0;  // s(lo) <= s <= s(hi)
  double hi = iv.u1;
  double u = iv.u0 + (iv.u1 - iv.u0) * (s - iv.s0) / (iv.s1 - iv.s0);
  constexpr double eps = std::numeric_limits<double>::epsilon();
  for (int it = 0; it < 100; ++it) {
    const double f = table_->reference_length_at(u) - s;
    if (f == 0.0) return u;
    (f < 0.0 ? lo : hi) = u;
    double next = u - f / table_->speed_at(u);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // Newton left the bracket: bisect
    const bool converged = std::abs(next - u) <= 2.0 * eps * std::max(1.0, std::abs(u));
    u = next;
    if (converged || hi - lo <= 2.0 * eps * std::max(1.0, std::abs(u))) return u;
  }
  return u;
}

}  // namespace nurbsd::planner
