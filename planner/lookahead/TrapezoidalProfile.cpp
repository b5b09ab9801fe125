#include "planner/lookahead/TrapezoidalProfile.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace nurbsd::planner {
namespace {

ProfileResult invalid(std::string why) { return {ProfileStatus::invalid_input, 0.0, "TrapezoidalProfile: " + why}; }

}  // namespace

ProfileResult TrapezoidalProfile::calculate(const Input& in, TrapezoidalProfile& out) {
  const double L = in.length;
  const double v0 = in.v_start;
  const double v1 = in.v_end;
  const double vmax = in.limits.v_max;
  const double a = in.limits.a_max;
  if (!std::isfinite(L) || L < 0.0) return invalid(fmt::format("length {} mm must be finite and >= 0", L));
  if (!std::isfinite(vmax) || vmax <= 0.0) return invalid(fmt::format("v_max {} mm/s must be finite and > 0", vmax));
  if (!std::isfinite(a) || a <= 0.0) return invalid(fmt::format("a_max {} mm/s^2 must be finite and > 0", a));
  if (!std::isfinite(v0) || v0 < 0.0 || v0 > vmax)
    return invalid(fmt::format("v_start {} mm/s must lie in [0, v_max = {}]", v0, vmax));
  if (!std::isfinite(v1) || v1 < 0.0 || v1 > vmax)
    return invalid(fmt::format("v_end {} mm/s must lie in [0, v_max = {}]", v1, vmax));

  // Reachable within L at a_max: |v1^2 - v0^2| <= 2 a L (with a rounding allowance of 1e-12).
  const double reach = 2.0 * a * L * (1.0 + 1e-12);
  if (v1 * v1 - v0 * v0 > reach) {
    const double best = std::sqrt(v0 * v0 + 2.0 * a * L);
    return {ProfileStatus::end_speed_unreachable, best,
            fmt::format("TrapezoidalProfile: v_end {} mm/s is out of reach over {} mm from {} mm/s at {} mm/s^2; "
                        "at most {} mm/s",
                        v1, L, v0, a, best)};
  }
  if (v0 * v0 - v1 * v1 > reach) {
    const double best = std::sqrt(v0 * v0 - 2.0 * a * L);
    return {ProfileStatus::end_speed_unreachable, best,
            fmt::format("TrapezoidalProfile: cannot slow from {} to {} mm/s within {} mm at {} mm/s^2; "
                        "at least {} mm/s",
                        v0, v1, L, a, best)};
  }

  TrapezoidalProfile p;
  p.length_ = L;
  p.v_start_ = v0;
  p.v_end_ = v1;
  p.a_ = a;
  // Peak of the triangle that accelerates from v0 and decelerates to v1 over exactly L.
  const double v_triangle = std::sqrt(std::max(0.0, a * L + 0.5 * (v0 * v0 + v1 * v1)));
  p.v_peak_ = std::max({std::min(v_triangle, vmax), v0, v1});
  p.t1_ = (p.v_peak_ - v0) / a;
  p.t3_ = (p.v_peak_ - v1) / a;
  const double ramps = (p.v_peak_ * p.v_peak_ - v0 * v0 + p.v_peak_ * p.v_peak_ - v1 * v1) / (2.0 * a);
  p.t2_ = p.v_peak_ > 0.0 ? std::max(0.0, L - ramps) / p.v_peak_ : 0.0;
  out = p;
  return {};
}

PathState TrapezoidalProfile::at(double t) const {
  const double total = duration();
  t = std::clamp(t, 0.0, total);
  if (t < t1_) return {v_start_ * t + 0.5 * a_ * t * t, v_start_ + a_ * t, a_, 0.0};
  if (t < t1_ + t2_) {
    const double s1 = v_start_ * t1_ + 0.5 * a_ * t1_ * t1_;
    return {s1 + v_peak_ * (t - t1_), v_peak_, 0.0, 0.0};
  }
  // Measured back from the end, so s(duration) is the length exactly.
  const double tau = total - t;
  if (t3_ <= 0.0) return {length_, v_end_, 0.0, 0.0};
  return {length_ - (v_end_ * tau + 0.5 * a_ * tau * tau), v_end_ + a_ * tau, -a_, 0.0};
}

}  // namespace nurbsd::planner
