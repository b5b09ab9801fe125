#pragma once
// Lookahead over the known path: one jerk-limited speed plan across consecutive segments that
// never exceeds the speed limit anywhere, and is always able to stop at the end of what is
// known. The plan is a chain of S-curve pieces joined at zero acceleration; pieces span as many
// segments as the limits allow, so runs of very short segments are crossed at full feed.
//
// Method: a backward pass from a stop at the planning horizon and a forward pass from the
// current state, over "anchors" (points where the plan touches its limit at zero acceleration).
// Planning starts with no anchors but the two ends; every piece is checked against the limits
// it spans, and the worst point it breaks becomes an anchor, until no piece breaks any. A
// re-plan starts from the last plan's anchors (from scratch if they no longer fit).
//
// The horizon is two stopping distances from v_max ahead (to the end of the section there),
// or the end of what is known if nearer; what lies beyond cannot change the next re-plan, and
// it bounds the work of one. So plan() must be called as motion runs (the planning thread
// does, every few milliseconds); a planner that is no longer called stops at its horizon.
//
// Not optimal where the limit falls or rises slowly over a long stretch: every anchor is a
// point of zero acceleration, so such a slope is followed in steps, below the limit (1.009 of
// the acceleration-limited lower bound on a 0.25 (mm/s)/mm ramp over 400 mm, in the tests).
//
// Re-planning (new segments, override, hold, abort) starts where the piece that runs at `now`
// next comes to zero acceleration, or, for operator actions, right away by releasing the
// current acceleration with one jerk phase. Where the new plan cannot start there (its limit
// at that point is below the old plan's speed), more of the old plan is kept, up to its stop.

#include <cstddef>
#include <vector>

#include "planner/limits/PathSpeedLimit.hpp"
#include "planner/lookahead/AnchorWindow.hpp"
#include "planner/lookahead/SpeedPlan.hpp"

namespace nurbsd::planner {

struct LookaheadLimits {
  double v_max = 0.0;  // machine's path speed limit, mm/s
  double a_max = 0.0;  // mm/s^2
  double j_max = 0.0;  // mm/s^3
  std::size_t min_window_segments = 200;
  // The interpolator's cycle, when it samples the plan at multiples of it (0: not known). A stop is
  // then a true one: the plan leaves it no earlier than the first cycle at or after it arrives, so
  // a setpoint lies at rest on the stop. Two setpoints around a stop of no duration would cut a
  // corner and step each axis's velocity between them, as a pass at speed does.
  double cycle_s = 0.0;
};

class LookaheadPlanner {
 public:
  // Starts at rest at path length s_start, at plan time 0. Throws on limits <= 0.
  explicit LookaheadPlanner(const LookaheadLimits& limits, double s_start = 0.0);

  // Adds a segment at the end of the known path (throws std::invalid_argument on a bad one). It
  // takes part from the next plan() on.
  void append(const PathSegment& segment);
  // Lowers the junction at the end of the last segment appended, before the next is (the plan stops
  // at the end of what is known, so no plan has passed it yet).
  void limit_last_junction(double v) { path_.limit_last_junction(v); }
  // True while the known path ahead of the state at `now` is shorter than twice the stopping
  // distance from v_max or holds fewer than min_window_segments segments.
  bool wants_segments(double now) const;

  // Re-plans with the segments appended so far. Returns false if no new plan could be made that
  // is able to stop within the known path (the old plan, which is, stays).
  bool plan(double now);
  // Feed override 0..2 (scales the programmed feed only), effective from `now`.
  bool set_override(double factor, double now);
  // Jerk-limited stop along the path, as soon as possible from `now`; resume() plans on.
  bool hold(double now);
  bool resume(double now);
  // Fastest stop along the path; the path beyond the stop is dropped.
  bool abort(double now);

  // Forgets the pieces that ended before `now` and the path behind them.
  void release_before(double now);

  const SpeedPlan& pieces() const { return plan_; }
  PathState at(double t) const;
  double end_time() const { return plan_.empty() ? rest_t_ : plan_.back().t_end(); }
  double known_end() const { return path_.end(); }
  double override_factor() const { return override_; }
  bool holding() const { return holding_; }
  const PathSpeedLimit& path() const { return path_; }

 private:
  enum class Goal { follow, stop };
  enum class Cut { release_now, next_rest, whole_piece };
  // For operator actions: release the running ramp now if that fits, else wait for less.
  static constexpr Cut right_away_[] = {Cut::release_now, Cut::next_rest, Cut::whole_piece};
  struct Origin {
    double t, s, v;
  };
  struct WindowResult {
    bool ok = false;
    double max_start_speed = 0.0;  // backward-pass limit at the origin when not ok
  };

  // An override of 0 is a stop that the next override change ends.
  Goal moving_goal() const { return override_ == 0.0 ? Goal::stop : Goal::follow; }
  bool replan(double now, Goal goal, const Cut* cuts, int cut_count);
  bool try_replan(double now, Goal goal, const Cut* cuts, int cut_count);
  bool plan_from(const Origin& o, Goal goal, SpeedPlan& out);
  WindowResult plan_window(const Origin& o, SpeedPlan& out);
  bool plan_transition(const Origin& o, SpeedPlan& out);
  // Whether the piece, placed at s0, stays within the limits with the feed scaled by override.
  bool fits_limits(const SCurveProfile& piece, double s0, double override) const;
  // When a piece that starts at rest at time t may start (see LookaheadLimits::cycle_s).
  double departure_time(double t) const;

  LookaheadLimits limits_;
  PathSpeedLimit path_;
  SpeedPlan plan_;
  double rest_s_, rest_t_ = 0.0;  // where the machine is when the plan is empty
  double override_ = 1.0;
  double relaxed_override_ = 1.0;  // the larger of the old and new factor while one changes
  double previous_override_ = 1.0;  // the factor before the last change
  bool holding_ = false;

  AnchorWindow window_;  // plan_window's workspace
  // Anchors of the last plan (path lengths), the start of the next when warm_start_ is set:
  // only for plain re-plans, since a changed override moves every limit.
  std::vector<double> anchor_s_;
  bool warm_start_ = false;
};

}  // namespace nurbsd::planner
