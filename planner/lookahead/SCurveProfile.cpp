#include "planner/lookahead/SCurveProfile.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace nurbsd::planner {

namespace {

bool finite_non_negative(double x) { return std::isfinite(x) && x >= 0.0; }

// Time of a zero-to-zero acceleration ramp that changes the speed by dv >= 0.
double ramp_time(double dv, double a_max, double j_max) {
  if (dv * j_max >= a_max * a_max) return dv / a_max + a_max / j_max;
  return 2.0 * std::sqrt(dv / j_max);
}

// d(ramp_length)/d(dv) with the low speed held fixed.
double ramp_length_slope(double v_lo, double dv, double a_max, double j_max) {
  if (dv * j_max >= a_max * a_max)
    return 0.5 * (dv / a_max + a_max / j_max) + 0.5 * (2.0 * v_lo + dv) / a_max;
  const double r = std::sqrt(dv / j_max);
  if (r == 0.0) return INFINITY;
  return r + (2.0 * v_lo + dv) / (2.0 * r * j_max);
}

// Position, speed and acceleration after time t of constant jerk from state x.
PathState advance(const PathState& x, double t) {
  PathState y;
  y.j = x.j;
  y.a = x.a + x.j * t;
  y.v = x.v + t * (x.a + 0.5 * x.j * t);
  y.s = x.s + t * (x.v + t * (0.5 * x.a + x.j * t / 6.0));
  return y;
}

}  // namespace

// Appends constant-jerk phases and keeps the running state; the one place that fills a profile.
class SCurveBuilder {
 public:
  explicit SCurveBuilder(double v0) { state_.v = v0; profile_.peak_speed_ = v0; }

  void phase(double duration, double jerk) {
    if (!(duration > 0.0)) return;
    if (profile_.phase_count_ == SCurveProfile::max_phases) throw std::logic_error("SCurveProfile: more than seven phases");
    SCurvePhase& p = profile_.phases_[profile_.phase_count_++];
    p.t0 = t_;
    p.duration = duration;
    p.start = state_;
    p.start.j = jerk;
    state_ = advance(p.start, duration);
    t_ += duration;
    profile_.peak_speed_ = std::max(profile_.peak_speed_, state_.v);
  }

  // A zero-to-zero acceleration ramp that changes the speed by sign * dv. The change is passed
  // on its own: taken as a difference of two speeds it would lose the digits of a small one.
  void ramp(double dv, double sign, double a_max, double j_max) {
    double t_jerk, t_const;
    if (dv * j_max >= a_max * a_max) {
      t_jerk = a_max / j_max;
      t_const = dv / a_max - t_jerk;
    } else {
      t_jerk = std::sqrt(dv / j_max);
      t_const = 0.0;
    }
    phase(t_jerk, sign * j_max);
    phase(t_const, 0.0);
    phase(t_jerk, -sign * j_max);
  }

  // Ends the profile; `length` and `v_end` are the exact targets the phases were computed
  // for, so the end state carries them rather than the rounded integral.
  SCurveProfile finish(double length, double v_end) {
    profile_.duration_ = t_;
    profile_.length_ = length;
    profile_.end_ = PathState{length, v_end, 0.0, 0.0};
    if (profile_.phase_count_ == 0) profile_.phases_[0].start = profile_.end_;
    return profile_;
  }

  PathState state() const { return state_; }

 private:
  SCurveProfile profile_;
  PathState state_;
  double t_ = 0.0;
};

double SCurveProfile::ramp_length(double v0, double v1, double a_max, double j_max) {
  return 0.5 * (v0 + v1) * ramp_time(std::abs(v1 - v0), a_max, j_max);
}

namespace {

// The speed change of max_ramp_speed.
double max_ramp_change(double v_lo, double length, double a_max, double j_max) {
  if (!(length > 0.0)) return 0.0;
  const double dv_corner = a_max * a_max / j_max;  // smallest change that reaches a_max
  const double length_corner = (2.0 * v_lo + dv_corner) * a_max / j_max;
  double dv;
  if (length <= length_corner) {
    // (2 v_lo + dv) sqrt(dv / j) = length; with x = sqrt(dv): x^3 + p x + q = 0, one real root.
    const double p = 2.0 * v_lo, q = -length * std::sqrt(j_max);
    // Cardano, x = u - w with u^3 - w^3 = -q, written without the cancellation of u - w.
    const double u = std::cbrt(-0.5 * q + std::sqrt(0.25 * q * q + p * p * p / 27.0));
    const double w = u > 0.0 ? p / (3.0 * u) : 0.0;
    double x = u > 0.0 ? -q / (u * u + u * w + w * w) : 0.0;
    for (int i = 0; i < 2; ++i) {  // one ulp-level polish
      const double d = 3.0 * x * x + p;
      if (d > 0.0) x -= (x * (x * x + p) + q) / d;
    }
    dv = x * x;
  } else {
    // (2 v_lo + dv)(dv / a + a / j) = 2 length: a quadratic in dv.
    const double b = 2.0 * v_lo + dv_corner;
    const double c = 2.0 * v_lo * dv_corner - 2.0 * length * a_max;  // < 0 here
    dv = -2.0 * c / (b + std::sqrt(b * b - 4.0 * c));
  }
  return std::max(dv, 0.0);
}

}  // namespace

double SCurveProfile::max_ramp_speed(double v_lo, double length, double a_max, double j_max) {
  return v_lo + max_ramp_change(v_lo, length, a_max, j_max);
}

namespace {

// Peak speed vp in [lo, hi] of a ramp-up/ramp-down pair that covers `length` exactly; the pair's
// length grows strictly with vp, so a bracketed Newton iteration converges (bounded steps).
double solve_peak(double v0, double v1, double length, double lo, double hi, double a_max,
                  double j_max) {
  auto f = [&](double vp) {
    return SCurveProfile::ramp_length(v0, vp, a_max, j_max) +
           SCurveProfile::ramp_length(vp, v1, a_max, j_max) - length;
  };
  auto df = [&](double vp) {
    return ramp_length_slope(v0, vp - v0, a_max, j_max) + ramp_length_slope(v1, vp - v1, a_max, j_max);
  };
  double x = hi;
  for (int i = 0; i < 100 && hi - lo > 1e-15 * hi; ++i) {
    const double fx = f(x);
    if (fx == 0.0) return x;
    if (fx > 0.0) hi = x; else lo = x;
    const double d = df(x);
    double next = std::isfinite(d) && d > 0.0 ? x - fx / d : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - x) <= 1e-16 * hi) { x = next; break; }
    x = next;
  }
  return x;
}

// Largest speed decrease reachable by one ramp down from v0 within `length`, on the branch where a
// lower end speed needs more length (the ramp length is not monotone near zero end speed).
double reachable_ramp_down(double v0, double v1, double length, double a_max, double j_max) {
  const double dv_corner = a_max * a_max / j_max;
  // The change with the longest ramp down from v0 (where d(ramp_length)/d(dv) = 0).
  double dv_peak = 2.0 * v0 / 3.0;
  if (dv_peak > dv_corner) dv_peak = std::max(v0 - 0.5 * dv_corner, dv_corner);
  double lo = 0.0, hi = std::min(dv_peak, v0 - v1);
  for (int i = 0; i < 200 && hi - lo > 1e-15 * v0; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (0.5 * (2.0 * v0 - mid) * ramp_time(mid, a_max, j_max) <= length) lo = mid; else hi = mid;
  }
  return lo;
}

double ramp_length_by_change(double v_lo, double dv, double a_max, double j_max) {
  return (v_lo + 0.5 * dv) * ramp_time(dv, a_max, j_max);
}

// Ramp up by dv_up, cruise at the peak for what is left of `length`, ramp down by dv_down to
// v1 (given, rather than computed from the changes, so that a stop ends at exactly zero).
SCurveProfile build(double v0, double dv_up, double dv_down, double v1, double length, double a_max, double j_max) {
  const double vp = v0 + dv_up;
  SCurveBuilder b(v0);
  b.ramp(dv_up, 1.0, a_max, j_max);
  const double ramps =
      ramp_length_by_change(v0, dv_up, a_max, j_max) + ramp_length_by_change(v1, dv_down, a_max, j_max);
  if (vp > 0.0) b.phase((length - ramps) / vp, 0.0);
  b.ramp(dv_down, -1.0, a_max, j_max);
  return b.finish(std::max(length, ramps), v1);
}

}  // namespace

namespace {

// v0 + sign * dv as a speed that calculate() accepts again for `length`: a small change on top
// of a large speed rounds when added, and the ramp length grows like its square root, so shave
// the change until the rounded speed fits.
double representable_end(double v0, double dv, double sign, double length, double a_max, double j_max) {
  for (double shave = 0.0; shave < 1.0; shave = shave == 0.0 ? 1e-12 : 10.0 * shave) {
    const double v = v0 + sign * dv * (1.0 - shave);
    if (SCurveProfile::ramp_length(v0, v, a_max, j_max) <= length * (1.0 + 1e-12)) return v;
  }
  return v0;
}

ProfileResult invalid(std::string why) { return {ProfileStatus::invalid_input, 0.0, "SCurveProfile: " + why}; }

}  // namespace

ProfileResult SCurveProfile::calculate(const Input& in, SCurveProfile& out) {
  const ProfileLimits& lim = in.limits;
  const double a = lim.a_max, j = lim.j_max;
  if (!finite_non_negative(in.length)) return invalid(fmt::format("length {} mm must be finite and >= 0", in.length));
  if (!(std::isfinite(lim.v_max) && lim.v_max > 0.0))
    return invalid(fmt::format("v_max {} mm/s must be finite and > 0", lim.v_max));
  if (!(std::isfinite(a) && a > 0.0)) return invalid(fmt::format("a_max {} mm/s^2 must be finite and > 0", a));
  if (!(std::isfinite(j) && j > 0.0)) return invalid(fmt::format("j_max {} mm/s^3 must be finite and > 0", j));
  if (!finite_non_negative(in.v_start) || in.v_start > lim.v_max)
    return invalid(fmt::format("v_start {} mm/s must lie in [0, v_max = {}]", in.v_start, lim.v_max));
  if (!finite_non_negative(in.v_end) || in.v_end > lim.v_max)
    return invalid(fmt::format("v_end {} mm/s must lie in [0, v_max = {}]", in.v_end, lim.v_max));

  const double v0 = in.v_start, v1 = in.v_end;
  const double direct = ramp_length(v0, v1, a, j);
  if (direct > in.length * (1.0 + 1e-12)) {  // beyond rounding
    // Not enough room: report how far toward v1 the length allows, never past it.
    if (v1 > v0) {
      const double best = representable_end(v0, std::min(max_ramp_change(v0, in.length, a, j), v1 - v0), 1.0, in.length, a, j);
      return {ProfileStatus::end_speed_unreachable, best,
              fmt::format("SCurveProfile: v_end {} mm/s is out of reach over {} mm from {} mm/s; at most {} mm/s", v1,
                          in.length, v0, best)};
    }
    const double best = std::max(representable_end(v0, reachable_ramp_down(v0, v1, in.length, a, j), -1.0, in.length, a, j), v1);
    return {ProfileStatus::end_speed_unreachable, best,
            fmt::format("SCurveProfile: cannot slow from {} to {} mm/s within {} mm; at least {} mm/s", v0, v1,
                        in.length, best)};
  }
  const double lo = std::max(v0, v1);
  // Slack within rounding of the single ramp: the peak is the higher end speed. (Solving for
  // it would turn the rounding into sqrt-sized extra ramps.)
  if (in.length - direct <= 1e-13 * in.length) {
    out = build(v0, lo - v0, lo - v1, v1, in.length, a, j);
    return {};
  }
  const double at_max = ramp_length(v0, lim.v_max, a, j) + ramp_length(lim.v_max, v1, a, j);
  double vp = at_max <= in.length ? lim.v_max : solve_peak(v0, v1, in.length, lo, lim.v_max, a, j);
  // Near the single ramp the needed rise above lo can be below one ulp of the speed, and the
  // rounded peak then needs more length than there is: cruise at lo instead (the time differs
  // by far less than a microsecond).
  if (lo > 0.0 && ramp_length_by_change(v0, vp - v0, a, j) + ramp_length_by_change(v1, vp - v1, a, j) >
                      in.length * (1.0 + 1e-12))
    vp = lo;
  out = build(v0, vp - v0, vp - v1, v1, in.length, a, j);
  return {};
}

PathState SCurveProfile::at(double t) const {
  if (phase_count_ == 0 || t <= 0.0) {
    PathState x = phases_[0].start;
    if (phase_count_ == 0) x.j = 0.0;
    return x;
  }
  if (t >= duration_) return end_;
  int i = phase_count_ - 1;
  while (i > 0 && phases_[i].t0 > t) --i;
  return advance(phases_[i].start, t - phases_[i].t0);
}

SCurveProfile SCurveProfile::released_at(double t) const {
  t = std::clamp(t, 0.0, duration_);
  SCurveBuilder b(start_speed());
  double j_max = 0.0;
  for (int i = 0; i < phase_count_; ++i) j_max = std::max(j_max, std::abs(phases_[i].start.j));
  for (int i = 0; i < phase_count_ && phases_[i].t0 < t; ++i) {
    const SCurvePhase& p = phases_[i];
    const PathState x = advance(p.start, std::min(p.duration, t - p.t0));
    const bool last = t <= p.t0 + p.duration;
    // Acceleration left at the cut (below rounding of the phase's own change counts as none).
    const bool at_rest = std::abs(x.a) <= 1e-9 * (std::abs(p.start.a) + std::abs(p.start.j) * p.duration);
    if (!last || at_rest) {
      b.phase(std::min(p.duration, t - p.t0), p.start.j);
    } else if (p.start.j != 0.0 && (p.start.j > 0.0) != (x.a > 0.0)) {
      // This phase is already taking the acceleration back to zero at full jerk: finish it.
      b.phase(-p.start.a / p.start.j, p.start.j);
    } else {
      b.phase(t - p.t0, p.start.j);
      b.phase(std::abs(x.a) / j_max, x.a > 0.0 ? -j_max : j_max);
    }
    if (last) break;
  }
  const PathState end = b.state();
  return b.finish(end.s, std::max(end.v, 0.0));  // a stop's rounding must not read as reversing
}

double SCurveProfile::time_at_length(double s) const {
  if (phase_count_ == 0 || s <= 0.0) return 0.0;
  if (s >= length_) return duration_;
  int i = phase_count_ - 1;
  while (i > 0 && phases_[i].start.s > s) --i;
  const SCurvePhase& p = phases_[i];
  double lo = 0.0, hi = p.duration, t = 0.5 * hi;
  for (int k = 0; k < 60 && hi - lo > 1e-15 * (p.t0 + hi); ++k) {
    const PathState x = advance(p.start, t);
    if (x.s > s) hi = t; else lo = t;
    double next = x.v > 0.0 ? t - (x.s - s) / x.v : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - t) <= 1e-16 * (p.t0 + hi)) { t = next; break; }
    t = next;
  }
  return p.t0 + t;
}

double SCurveProfile::speed_at_length(double s) const {
  if (phase_count_ == 0 || s <= 0.0) return start_speed();
  if (s >= length_) return end_.v;
  int i = phase_count_ - 1;
  while (i > 0 && phases_[i].start.s > s) --i;
  const PathState& x = phases_[i].start;
  if (x.j == 0.0) {
    if (x.a == 0.0) return x.v;
    return std::sqrt(std::max(x.v * x.v + 2.0 * x.a * (s - x.s), 0.0));  // v^2 linear in s
  }
  return at(time_at_length(s)).v;
}

double SCurveProfile::next_rest_time(double t) const {
  for (int i = 0; i < phase_count_; ++i) {
    const SCurvePhase& p = phases_[i];
    const double t_end = p.t0 + p.duration;
    if (t_end < t) continue;
    if (p.start.j == 0.0 && p.start.a == 0.0) return std::max(t, p.t0);  // cruising
    const double a_end = p.start.a + p.start.j * p.duration;
    if (std::abs(a_end) <= 1e-9 * std::abs(p.start.j) * p.duration || i == phase_count_ - 1) return t_end;
  }
  return duration_;
}

}  // namespace nurbsd::planner
