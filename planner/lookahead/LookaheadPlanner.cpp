#include "planner/lookahead/LookaheadPlanner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "planner/lookahead/PieceSpeeds.hpp"

namespace nurbsd::planner {

using lookahead_detail::exceeds;
using lookahead_detail::peak_range;

namespace {

constexpr double tol = lookahead_detail::speed_tol;
constexpr double passed_mm = 1e-9;  // a boundary this close ahead of a plan's origin counts as behind it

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
  const double horizon = o.s + 2.0 * SCurveProfile::ramp_length(limits_.v_max, 0.0, a_max, j_max);
  window_.set_boundaries(path_, k0, o.s, o.v, horizon, override_);
  // Faster than the first section allows (the override just came down): not plannable from
  // here without the transition.
  if (exceeds(o.v, window_.first_cap())) {
    result.max_start_speed = window_.first_cap();
    return result;
  }
  // Start from the anchors of the last plan that lie ahead (they still touch their limits:
  // more path only makes the plan faster), so that a re-plan rarely needs to refine.
  window_.seed_anchors(warm_start_ ? &anchor_s_ : nullptr);
  for (std::size_t iteration = 0; iteration <= window_.section_count(); ++iteration) {
    const double max_start_speed = window_.backward_pass(a_max, j_max);
    // Strictly: the origin's speed is the old plan's, and the first piece must ramp from it to
    // the next anchor in what is left of the path. Above the backward pass by even a rounding,
    // that ramp does not fit, and for a stop no end speed near the asked one does either (a ramp
    // down from v0 is longest toward v0 / 3, not at 0). Such an origin is where the old plan was
    // already slowing at the limit; the caller keeps more of the old plan instead.
    if (o.v > max_start_speed) {
      result.max_start_speed = max_start_speed;
      return result;
    }
    window_.forward_pass(o.v, a_max, j_max);
    const std::size_t first_piece = out.size();
    double t = o.t;
    window_.begin_refinement();
    for (std::size_t q = 0; q < window_.piece_count(); ++q) {
      const AnchorWindow::Piece piece = window_.piece(q, a_max, j_max);
      if (window_.starts_at_rest(q)) t = departure_time(t);
      out.push_back({t, window_.piece_start(q), piece.profile});
      t += piece.profile.duration();
      window_.anchor_worst_limit(q, piece);
    }
    if (!window_.refine()) {
      window_.inner_anchors(anchor_s_);
      result.ok = true;
      return result;
    }
    out.resize(first_piece);
  }
  throw std::logic_error("lookahead: anchor refinement did not settle");
}

}  // namespace nurbsd::planner
