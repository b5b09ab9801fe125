#include "planner/lookahead/LookaheadPlanner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

namespace nurbsd::planner {

namespace {

constexpr double tol = 1e-9;  // relative slack for rounding in speed comparisons
constexpr double passed_mm = 1e-9;  // a boundary this close ahead of a plan's origin counts as behind it

// Highest speed at one end of a stretch of length d whose other end is at lo, both at zero
// acceleration; shaved so that the ramp recomputed from the two speeds still fits in d.
double reach(double lo, double d, double a, double j) {
  const double hi = SCurveProfile::max_ramp_speed(lo, d, a, j);
  return lo + (hi - lo) * (1.0 - 1e-7);
}

bool exceeds(double v, double cap) { return v > cap * (1.0 + tol) + 1e-12; }

// Path lengths (from the piece start) where the piece is at its peak speed: the cruise, or the
// single point between ramp up and ramp down. The peak is always at a phase boundary.
std::pair<double, double> peak_range(const SCurveProfile& p) {
  const double peak = p.peak_speed();
  double first = -1.0, last = 0.0;
  auto visit = [&](const PathState& x) {
    if (x.v >= peak * (1.0 - 1e-15)) {
      if (first < 0.0) first = x.s;
      last = x.s;
    }
  };
  for (int i = 0; i < p.phase_count(); ++i) visit(p.phase(i).start);
  visit(p.end_state());
  return {std::max(first, 0.0), last};
}

}  // namespace

LookaheadPlanner::LookaheadPlanner(const LookaheadLimits& limits, double s_start)
    : limits_(limits), path_(limits.v_max, s_start), rest_s_(s_start) {
  if (!(limits.v_max > 0.0 && limits.a_max > 0.0 && limits.j_max > 0.0 && std::isfinite(limits.v_max) &&
        std::isfinite(limits.a_max) && std::isfinite(limits.j_max)))
    throw std::invalid_argument("lookahead limits v_max, a_max, j_max must be finite and > 0");
  if (!(limits.cycle_s >= 0.0 && std::isfinite(limits.cycle_s)))
    throw std::invalid_argument("lookahead cycle must be finite and >= 0");
}

void LookaheadPlanner::append(const PathSegment& segment) { path_.append(segment); }

PathState LookaheadPlanner::at(double t) const {
  if (!plan_.empty()) return state_at(plan_, t);
  PathState x;
  x.s = rest_s_;
  return x;
}

bool LookaheadPlanner::wants_segments(double now) const {
  const double stop = SCurveProfile::ramp_length(limits_.v_max, 0.0, limits_.a_max, limits_.j_max);
  const double ahead = known_end() - at(now).s;
  return ahead < 2.0 * stop || path_.segments() < limits_.min_window_segments;
}

void LookaheadPlanner::release_before(double now) {
  while (plan_.size() > 1 && plan_.front().t_end() <= now) plan_.pop_front();
  if (plan_.size() == 1 && plan_.front().t_end() <= now) {
    rest_s_ = plan_.front().s_end();
    rest_t_ = plan_.front().t_end();
    if (plan_.front().profile.end_speed() == 0.0) plan_.clear();
  }
  path_.drop_before(plan_.empty() ? rest_s_ : plan_.front().s0);
}

bool LookaheadPlanner::plan(double now) {
  if (holding_) return true;  // the hold's stop stands until resume()
  // New segments only raise what the backward pass allows; no need to cut a ramp that is
  // speeding up. A ramp slowing down toward the old end of the path is released, though.
  static constexpr Cut at_rest_points[] = {Cut::next_rest, Cut::whole_piece};
  warm_start_ = true;
  const bool ok = at(now).a < 0.0 ? replan(now, moving_goal(), right_away_, 3)
                                  : replan(now, moving_goal(), at_rest_points, 2);
  warm_start_ = false;
  return ok;
}

bool LookaheadPlanner::set_override(double factor, double now) {
  if (!(factor >= 0.0 && factor <= 2.0)) throw std::invalid_argument("feed override must be within 0..2");
  // While changing, what ran under the old factor may still run until it has slowed down.
  relaxed_override_ = std::max(override_, factor);
  previous_override_ = override_;
  override_ = factor;
  bool ok = true;
  if (!holding_) ok = replan(now, moving_goal(), right_away_, 3);
  relaxed_override_ = override_;
  return ok;
}

bool LookaheadPlanner::hold(double now) {
  holding_ = true;
  return replan(now, Goal::stop, right_away_, 3);
}

bool LookaheadPlanner::resume(double now) {
  holding_ = false;
  return replan(now, moving_goal(), right_away_, 3);
}

bool LookaheadPlanner::abort(double now) {
  const bool ok = replan(now, Goal::stop, right_away_, 3);
  path_.truncate_at(plan_.empty() ? rest_s_ : plan_.back().s_end());
  holding_ = false;
  return ok;
}

bool LookaheadPlanner::replan(double now, Goal goal, const Cut* cuts, int cut_count) {
  if (try_replan(now, goal, cuts, cut_count)) return true;
  if (goal != Goal::stop || previous_override_ <= relaxed_override_) return false;
  // A stop only slows down from the plan it leaves, and that plan may still be slowing from
  // the factor before the last change (to a lower one, or to 0): such a stop is held to the
  // feed at that factor, as the motion it leaves is. Only when it does not fit the current one.
  const double relaxed = relaxed_override_;
  relaxed_override_ = previous_override_;
  const bool ok = try_replan(now, goal, cuts, cut_count);
  relaxed_override_ = relaxed;
  return ok;
}

bool LookaheadPlanner::try_replan(double now, Goal goal, const Cut* cuts, int cut_count) {
  // The piece running at `now`; if none runs, the machine is at rest where the plan ended.
  std::size_t p = plan_.size();
  if (!plan_.empty() && now < plan_.back().t_end()) {
    auto it = std::upper_bound(plan_.begin(), plan_.end(), now,
                               [](double t, const PlannedPiece& q) { return t < q.t0; });
    p = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - plan_.begin() - 1, 0));
  }
  SpeedPlan fresh;
  if (p == plan_.size() || plan_[p].t_end() <= now) {
    // At rest (the plan ended, or a pause between a stop and the next piece): start from here, now.
    const double s = p == plan_.size() ? (plan_.empty() ? rest_s_ : plan_.back().s_end()) : plan_[p].s_end();
    const Origin o{std::max(now, p == plan_.size() ? end_time() : plan_[p].t_end()), s, 0.0};
    if (!plan_from(o, goal, fresh)) return false;
    if (p < plan_.size()) plan_.resize(p + 1);
    for (PlannedPiece& q : fresh) plan_.push_back(q);
    return true;
  }
  const PlannedPiece& running = plan_[p];
  for (int c = 0; c < cut_count; ++c) {
    SCurveProfile head = running.profile;
    if (cuts[c] == Cut::release_now) head = running.profile.released_at(now - running.t0);
    else if (cuts[c] == Cut::next_rest) head = running.profile.released_at(running.profile.next_rest_time(now - running.t0));
    // A released ramp runs differently from `now` on than planned: it must suit the limits too.
    if (cuts[c] == Cut::release_now && !fits_limits(head, running.s0, relaxed_override_)) continue;
    const Origin o{running.t0 + head.duration(), running.s0 + head.length(), head.end_speed()};
    fresh.clear();
    if (!plan_from(o, goal, fresh)) continue;
    plan_.resize(p + 1);
    plan_[p].profile = head;
    for (PlannedPiece& q : fresh) plan_.push_back(q);
    return true;
  }
  // Refinement can pin the new plan at zero acceleration where the old one passed with some
  // (along a slowly falling limit, closer anchors descend more slowly than the old plan did,
  // and the new plan's limit at the origin comes out below the speed there): keep more of the
  // old pieces (which fit) and plan on from the end of one of them. One by one, then doubling,
  // up to the last, which ends at rest, from where a plan can always be made.
  if (goal == Goal::follow && plan_.size() > p + 1)
    for (std::size_t step = 1;; step = step < 8 ? step + 1 : 2 * step) {
      const std::size_t keep = std::min(p + step, plan_.size() - 1);
      const PlannedPiece& last = plan_[keep];
      fresh.clear();
      if (plan_from({last.t_end(), last.s_end(), last.profile.end_speed()}, goal, fresh)) {
        plan_.resize(keep + 1);
        for (PlannedPiece& q : fresh) plan_.push_back(q);
        return true;
      }
      if (keep == plan_.size() - 1) break;
    }
  return false;
}

bool LookaheadPlanner::plan_from(const Origin& o, Goal goal, SpeedPlan& out) {
  if (goal == Goal::stop) {
    if (o.v == 0.0) return true;
    const double d = SCurveProfile::ramp_length(o.v, 0.0, limits_.a_max, limits_.j_max);
    if (o.s + d > path_.end() * (1.0 + tol) + 1e-12) return false;
    SCurveProfile stop;
    if (!SCurveProfile::calculate({d, o.v, 0.0, {o.v, limits_.a_max, limits_.j_max}}, stop).ok() ||
        !fits_limits(stop, o.s, relaxed_override_))
      return false;
    out.push_back({o.t, o.s, stop});
    return true;
  }
  const WindowResult first = plan_window(o, out);
  if (first.ok) return true;
  out.clear();
  // Above its limit by a rounding only: the old plan already slows at that limit from here,
  // and the caller's next cut keeps it (see plan_window); no other plan would start faster.
  if (!exceeds(o.v, first.max_start_speed)) return false;
  if (warm_start_) {
    // An anchor of the last plan can pin the plan at zero acceleration where the new one
    // must not be; refine from scratch.
    warm_start_ = false;
    const bool ok = plan_window(o, out).ok;
    warm_start_ = true;
    if (ok) return true;
    out.clear();
  }
  return relaxed_override_ > override_ && plan_transition(o, out);
}

// When the override has just come down, the current speed can be above what the scaled feed
// allows: slow down with one ramp right away (within the limits of the old factor), then plan
// on from where it ends. The ramp's end speed is lowered until the rest can be planned.
bool LookaheadPlanner::plan_transition(const Origin& o, SpeedPlan& out) {
  const double a = limits_.a_max, j = limits_.j_max;
  std::size_t k = path_.section_at(o.s);
  if (k >= path_.size()) return false;
  double target = std::min(o.v, PathSpeedLimit::cap(path_[k], override_));
  for (int attempt = 0; attempt < 12; ++attempt) {
    // The ramp's end speed must suit every limit the ramp ends in or passes.
    double d = 0.0;
    for (int i = 0; i < 8; ++i) {
      d = SCurveProfile::ramp_length(o.v, target, a, j);
      double lowest = target;
      for (std::size_t m = k; m < path_.size() && path_[m].s_begin <= o.s + d; ++m)
        lowest = std::min(lowest, PathSpeedLimit::cap(path_[m], override_));
      if (lowest >= target) break;
      target = lowest;
    }
    if (o.s + d >= path_.end()) {
      if (target == 0.0) return false;
      target = 0.0;
      continue;
    }
    SCurveProfile ramp;
    if (!SCurveProfile::calculate({d, o.v, target, {o.v, a, j}}, ramp).ok() || !fits_limits(ramp, o.s, relaxed_override_))
      return false;
    out.clear();
    out.push_back({o.t, o.s, ramp});
    const Origin next{o.t + ramp.duration(), o.s + d, target};
    const WindowResult rest = plan_window(next, out);
    if (rest.ok) return true;
    if (target == 0.0) return false;
    target = std::min(target * 0.999, rest.max_start_speed);
  }
  return false;
}

bool LookaheadPlanner::fits_limits(const SCurveProfile& piece, double s0, double override) const {
  const double s1 = s0 + piece.length();
  const auto [peak_a, peak_b] = peak_range(piece);
  for (std::size_t k = path_.section_at(s0); k < path_.size() && path_[k].s_begin < s1; ++k) {
    const PathSpeedLimit::Section& sec = path_[k];
    const double a = std::max(sec.s_begin, s0) - s0, b = std::min(sec.s_end, s1) - s0;
    double v = std::max(piece.speed_at_length(a), piece.speed_at_length(b));
    if (peak_a <= b && peak_b >= a) v = piece.peak_speed();
    if (exceeds(v, PathSpeedLimit::cap(sec, override))) return false;
    // A piece that ends within rounding of a junction has reached it: the next plan starts past it
    // (plan_window), so its speed there is the junction's to allow. A released ramp that ended a
    // nanometre short of a G61 corner at a^2/j went through it unchecked.
    if (sec.s_end < s1 + passed_mm && exceeds(piece.speed_at_length(std::min(sec.s_end - s0, piece.length())), sec.junction))
      return false;
  }
  return true;
}

double LookaheadPlanner::departure_time(double t) const {
  const double c = limits_.cycle_s;
  if (!(c > 0.0)) return t;
  // Within rounding after a cycle is at that cycle: the setpoint there is at rest on the stop.
  return std::max(t, c * std::ceil(t / c - 1e-9));
}

LookaheadPlanner::WindowResult LookaheadPlanner::plan_window(const Origin& o, SpeedPlan& out) {
  const double a_max = limits_.a_max, j_max = limits_.j_max;
  WindowResult result;
  // A boundary within rounding behind the origin was passed already (at a speed it allowed:
  // fits_limits checks the pieces that end there).
  const std::size_t k0 = path_.section_at(o.s + passed_mm);
  if (k0 >= path_.size()) {  // at the end of the known path: only standing still fits
    result.ok = o.v == 0.0;
    return result;
  }
  // Local boundaries 0..n: pos_[0] the origin, pos_[i] the end of local section i (1..n), up
  // to the horizon (see the header).
  const double horizon =
      o.s + 2.0 * SCurveProfile::ramp_length(limits_.v_max, 0.0, limits_.a_max, limits_.j_max);
  const std::size_t k_last = std::min(path_.section_at(horizon), path_.size() - 1);
  const std::size_t n = k_last + 1 - k0;
  pos_.assign(n + 1, 0.0);
  cap_.assign(n + 2, std::numeric_limits<double>::infinity());
  boundary_cap_.assign(n + 1, 0.0);
  pos_[0] = o.s;
  for (std::size_t i = 1; i <= n; ++i) {
    pos_[i] = path_[k0 + i - 1].s_end;
    cap_[i] = PathSpeedLimit::cap(path_[k0 + i - 1], override_);
  }
  boundary_cap_[0] = o.v;
  for (std::size_t i = 1; i < n; ++i)
    boundary_cap_[i] = std::min({cap_[i], cap_[i + 1], path_[k0 + i - 1].junction});
  boundary_cap_[n] = 0.0;  // stop at the horizon

  // Faster than the first section allows (the override just came down): not plannable from
  // here without the transition.
  if (exceeds(o.v, cap_[1])) {
    result.max_start_speed = cap_[1];
    return result;
  }
  // Start from the anchors of the last plan that lie ahead (they still touch their limits:
  // more path only makes the plan faster), so that a re-plan rarely needs to refine.
  anchors_.assign(1, 0);
  if (warm_start_)
    for (double s_anchor : anchor_s_)
      if (auto it = std::lower_bound(pos_.begin() + 1, pos_.end() - 1, s_anchor); it != pos_.end() - 1 && *it == s_anchor)
        anchors_.push_back(static_cast<std::size_t>(it - pos_.begin()));
  anchors_.push_back(n);
  checked_end_.assign(n + 1, n + 1);
  checked_v0_.resize(n + 1);
  checked_v1_.resize(n + 1);
  for (std::size_t iteration = 0; iteration <= n; ++iteration) {
    const std::size_t m = anchors_.size();
    // Backward pass from the stop, forward pass from the origin, over the anchors.
    back_.assign(m, 0.0);
    for (std::size_t q = m - 1; q-- > 0;) {
      const double d = pos_[anchors_[q + 1]] - pos_[anchors_[q]];
      // Unshaved at the origin: its speed is given, and a re-plan often starts exactly where
      // the last plan's ramp into the next anchor begins.
      back_[q] = q == 0 ? SCurveProfile::max_ramp_speed(back_[1], d, a_max, j_max)
                        : std::min(boundary_cap_[anchors_[q]], reach(back_[q + 1], d, a_max, j_max));
    }
    // Strictly: the origin's speed is the old plan's, and the first piece must ramp from it to
    // the next anchor in what is left of the path. Above back_[0] by even a rounding, that ramp
    // does not fit, and for a stop no end speed near the asked one does either (a ramp down
    // from v0 is longest toward v0 / 3, not at 0). Such an origin is where the old plan was
    // already slowing at the limit; the caller keeps more of the old plan instead.
    if (o.v > back_[0]) {
      result.max_start_speed = back_[0];
      return result;
    }
    fwd_.assign(m, o.v);
    for (std::size_t q = 1; q < m; ++q) {
      const double d = pos_[anchors_[q]] - pos_[anchors_[q - 1]];
      fwd_[q] = std::min(back_[q], reach(fwd_[q - 1], d, a_max, j_max));
    }
    // One piece per pair of anchors, checked against every limit it spans.
    const std::size_t first_piece = out.size();
    double t = o.t;
    added_.clear();
    for (std::size_t q = 0; q + 1 < m; ++q) {
      const std::size_t ia = anchors_[q], ib = anchors_[q + 1];
      double v_top = std::max(fwd_[q], fwd_[q + 1]), lowest = std::numeric_limits<double>::infinity();
      for (std::size_t i = ia + 1; i <= ib; ++i) {
        v_top = std::max(v_top, cap_[i]);
        lowest = std::min(lowest, cap_[i]);
        if (i < ib) lowest = std::min(lowest, boundary_cap_[i]);
      }
      const double length = pos_[ib] - pos_[ia];
      SCurveProfile piece;
      ProfileResult r = SCurveProfile::calculate({length, fwd_[q], fwd_[q + 1], {v_top, a_max, j_max}}, piece);
      if (r.status == ProfileStatus::end_speed_unreachable && std::abs(r.reachable_end_speed - fwd_[q + 1]) <= tol * v_top) {
        // Rounding at the edge of what the passes allowed: end at the speed that fits.
        fwd_[q + 1] = r.reachable_end_speed;
        r = SCurveProfile::calculate({length, fwd_[q], fwd_[q + 1], {v_top, a_max, j_max}}, piece);
      }
      if (!r.ok()) throw std::logic_error("lookahead: no profile for a piece the passes allowed: " + r.message);
      if (std::abs(piece.length() - length) > 1e-9 * length + 1e-12)
        throw std::logic_error(fmt::format("lookahead: piece length {} for a span of {} (v0={} v1={} top={})",
                                           piece.length(), length, fwd_[q], fwd_[q + 1], v_top));
      if (fwd_[q] == 0.0) t = departure_time(t);
      out.push_back({t, pos_[ia], piece});
      t += piece.duration();
      if (!exceeds(piece.peak_speed(), lowest)) continue;
      // Checked in an earlier round with the same ends and speeds.
      if (checked_end_[ia] == ib && checked_v0_[ia] == fwd_[q] && checked_v1_[ia] == fwd_[q + 1]) continue;
      // Find the limit the piece breaks worst: at a boundary, or inside a section at its peak.
      const auto [peak_a, peak_b] = peak_range(piece);
      double worst = 1.0 + tol;
      std::size_t worst_i = 0;
      bool worst_is_section = false;
      double v_prev = fwd_[q];
      for (std::size_t i = ia + 1; i <= ib; ++i) {
        // Only limits below the peak can be broken; the speed is needed only next to them.
        const bool needed = cap_[i] < piece.peak_speed() || (i < ib && boundary_cap_[i] < piece.peak_speed()) ||
                            (i < ib && cap_[i + 1] < piece.peak_speed());
        if (!needed) {
          v_prev = -1.0;  // unknown, and not needed by the next section either
          continue;
        }
        const double v_here = i == ib ? fwd_[q + 1] : piece.speed_at_length(pos_[i] - pos_[ia]);
        if (i < ib && exceeds(v_here, boundary_cap_[i])) {
          const double ratio = v_here / std::max(boundary_cap_[i], 1e-12);
          if (ratio > worst) worst = ratio, worst_i = i, worst_is_section = false;
        }
        const double a = pos_[i - 1] - pos_[ia], b = pos_[i] - pos_[ia];
        if (v_prev < 0.0) v_prev = piece.speed_at_length(a);
        const double v_in = peak_a <= b && peak_b >= a ? piece.peak_speed() : std::max(v_prev, v_here);
        if (exceeds(v_in, cap_[i]) && v_in / cap_[i] > worst) worst = v_in / cap_[i], worst_i = i, worst_is_section = true;
        v_prev = v_here;
      }
      if (worst_i == 0) {
        checked_end_[ia] = ib, checked_v0_[ia] = fwd_[q], checked_v1_[ia] = fwd_[q + 1];
        continue;
      }
      if (worst_is_section) {
        // Cruise through that section: anchor both its ends.
        if (worst_i - 1 > ia) added_.push_back(worst_i - 1);
        if (worst_i < ib) added_.push_back(worst_i);
      } else {
        // Touch the broken limit, and the whole run of equal limits it belongs to.
        std::size_t lo = worst_i, hi = worst_i;
        while (lo - 1 > ia && boundary_cap_[lo - 1] == boundary_cap_[worst_i]) --lo;
        while (hi + 1 < ib && boundary_cap_[hi + 1] == boundary_cap_[worst_i]) ++hi;
        added_.push_back(lo);
        if (hi != lo) added_.push_back(hi);
      }
    }
    if (added_.empty()) {
      anchor_s_.clear();
      for (std::size_t q = 1; q + 1 < anchors_.size(); ++q) anchor_s_.push_back(pos_[anchors_[q]]);
      result.ok = true;
      return result;
    }
    out.resize(first_piece);
    anchors_.insert(anchors_.end(), added_.begin(), added_.end());
    std::sort(anchors_.begin(), anchors_.end());
    anchors_.erase(std::unique(anchors_.begin(), anchors_.end()), anchors_.end());
  }
  throw std::logic_error("lookahead: anchor refinement did not settle");
}

}  // namespace nurbsd::planner
