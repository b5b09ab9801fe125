#include "planner/trajectory/PathPlanner.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "planner/limits/CurveSpeedLimit.hpp"
#include "planner/limits/MoveSpeedLimits.hpp"
#include "planner/trajectory/InnerCornerSplit.hpp"

namespace nurbsd::planner {

namespace {

LookaheadLimits lookahead_limits(const PathPlannerOptions& o) {
  if (const std::string err = check_limits(o.limits); !err.empty()) throw std::invalid_argument(err);
  if (!(o.plan_step_s > 0.0)) throw std::invalid_argument("plan step must be > 0 s");
  return {o.limits.max_feed_mm_s, o.limits.max_accel_mm_s2, o.limits.max_jerk_mm_s3, o.min_window_segments,
          o.limits.cycle_s};
}

}  // namespace

PathPlanner::PathPlanner(PathSource& source, const PathPlannerOptions& options)
    : source_(&source), options_(options), lookahead_(lookahead_limits(options)), splice_(options.limits) {
  if (options.kinematics)
    joints_.emplace(*options.kinematics, options.tool_orientation, JointSpeedLimitOptions{options.limits.max_accel_mm_s2});
}

void PathPlanner::plan_until(double t) {
  while (!finished_ && published_until_ < t) {
    if (standing()) break;
    pull();
    replan();
    publish();
    const bool at_rest = lookahead_.end_time() <= clock_;
    if (dwell_s_ >= 0.0 && at_rest) {
      if (next_stop_) {
        next_stop_->t = lookahead_.end_time();
        waiting_ = next_stop_->wait;
        stops_.push_back(*next_stop_);
        next_stop_.reset();
      }
      if (!waiting_) resume_at_ = lookahead_.end_time() + dwell_s_;
      dwell_s_ = -1.0;
    }
    // A stop the operator asked for, or one that waits, is no end of the program.
    if (source_done_ && !splice_.waiting() && at_rest && resume_at_ < 0.0 && !operator_stop() && !waiting_) {
      finished_ = true;
      break;
    }
    double next = clock_ + options_.plan_step_s;
    if (resume_at_ >= 0.0 && next >= resume_at_) {
      next = std::max(resume_at_, clock_);
      resume_at_ = -1.0;
    }
    clock_ = next;
  }
}

void PathPlanner::replan() {
  bool ok = false;
  try {
    ok = lookahead_.plan(clock_);
  } catch (const std::logic_error& e) {
    // The lookahead leaves its last plan (which can stop within the known path) untouched when a
    // re-plan fails; count it and go on with that plan, but never loop without end.
    if (stats_.failed_replans == 0) stats_.first_failure = e.what();
  }
  if (ok) {
    ++stats_.replans;
    failed_in_a_row_ = 0;
    return;
  }
  ++stats_.failed_replans;
  if (++failed_in_a_row_ > max_failed_in_a_row)
    throw std::runtime_error("lookahead: no plan in " + std::to_string(max_failed_in_a_row) +
                             " re-plans in a row; first failure: " + stats_.first_failure);
}

void PathPlanner::pull() {
  while (!source_done_ && dwell_s_ < 0.0 && resume_at_ < 0.0 && !waiting_ && lookahead_.wants_segments(clock_)) {
    std::optional<PathItem> item = source_->next();
    if (!item) {
      source_done_ = true;
      flush_pending();
      return;
    }
    add(*item);
  }
}

void PathPlanner::add(PathItem& item) {
  ++stats_.items;
  if (!item.curve) {
    flush_pending();
    dwell_s_ = std::max(0.0, item.stop_s);
    if (item.event != 0 || item.wait) next_stop_ = PlannedStop{0.0, item.event, item.line, item.wait};
    return;
  }
  // A corner inside the move's curve is joined as a corner between two moves.
  for (PathItem& piece : split_at_inner_corners(std::move(item))) splice_.add(piece, spliced_);
  append_spliced();
}

void PathPlanner::flush_pending() {
  splice_.stop(spliced_);
  append_spliced();
}

void PathPlanner::append_spliced() {
  for (SplicedSegment& piece : spliced_) {
    PlannedSegment& seg = piece.segment;
    const ArcLengthTable& limits_table = piece.limits_table ? *piece.limits_table : *seg.table;
    // A joint move's virtual line carries only the path limits that were mapped onto its joints; the
    // robot then stands at its target, where the next move's joints start.
    if (seg.joint_move && joints_) joints_->stand_at(seg.joint_move->target);
    PathSegment limits{seg.length(), piece.feed_mm_s,
                       seg.joint_move ? curve_speed_limits(limits_table, options_.limits)
                                      : move_speed_limits(limits_table, seg.orientation.get(), seg.line, options_.limits,
                                                          piece.max_orientation_speed_rad_s, joints_ ? &*joints_ : nullptr,
                                                          seg.turn_on_spot),
                       piece.junction_v_max};
    limits.limits.back().s_end = limits.length;  // the coarse table's length may differ in the last digits
    if (joints_) limit_joint_junction(seg);
    seg.s_begin = s_next_;
    seg.feed_mm_s = piece.feed_mm_s;
    seg.index = stats_.segments;
    lookahead_.append(limits);
    s_next_ += limits.length;
    stats_.path_length_mm += limits.length;
    ++stats_.segments;
    segments_.push_back(std::move(seg));
  }
  spliced_.clear();
  stats_.blends = splice_.blends();
}

void PathPlanner::limit_joint_junction(const PlannedSegment& seg) {
  // A joint move and a turn on the spot start and end at rest; a Cartesian move's joint rates join the last one's.
  if (seg.joint_move || seg.turn_on_spot) {
    joint_exit_.reset();
    return;
  }
  if (joint_exit_) {
    const KinkPath path{options_.limits.cycle_s, options_.limits.max_accel_mm_s2, options_.limits.max_jerk_mm_s3};
    const double v = joint_junction_speed_limit(*joint_exit_, joints_->entry_rates(), options_.kinematics->joints(), path);
    // As at a corner: slower than one cycle of full path acceleration is a stop.
    lookahead_.limit_last_junction(v < path.accel * path.cycle_s ? 0.0 : v);
  }
  joint_exit_ = joints_->exit_rates();
}

void PathPlanner::publish() {
  // Pieces that end by the last one published went out already; no re-plan reaches behind `now`.
  // (Not "by the last publication's clock": a piece that straddled that clock was not published, and
  // a re-plan since may have cut it short of the clock; republish() once lost the 30 ms of motion
  // between an override's `now` and the planning clock ahead of it, and the setpoints jumped 4 mm.)
  for (const PlannedPiece& p : lookahead_.pieces()) {
    if (p.t_end() > clock_) break;
    if (p.t_end() <= published_until_ && published_clock_ >= 0.0) continue;
    pieces_.push_back(p);
    published_until_ = p.t_end();
  }
  published_clock_ = clock_;
  lookahead_.release_before(std::min(clock_, keep_from_));
}

bool PathPlanner::operator_stop() const { return lookahead_.holding() || lookahead_.override_factor() == 0.0; }

bool PathPlanner::standing() const {
  return (operator_stop() || waiting_) && lookahead_.end_time() <= published_until_;
}

std::optional<PlannedStop> PathPlanner::take_stop(double t) {
  if (stops_.empty() || stops_.front().t > t) return std::nullopt;
  const PlannedStop stop = stops_.front();
  stops_.pop_front();
  return stop;
}

void PathPlanner::release_stop(double now) {
  if (!waiting_) return;
  waiting_ = false;
  // Planning goes on from now: the rest since the stop is no dwell to step through.
  clock_ = std::max(clock_, now);
}

bool PathPlanner::hold(double now) { return republish(lookahead_.hold(now), now); }
bool PathPlanner::resume(double now) { return republish(lookahead_.resume(now), now); }
bool PathPlanner::set_override(double factor, double now) {
  return republish(lookahead_.set_override(factor, now), now);
}

bool PathPlanner::abort(double now) {
  // Standing at a stop that waits, the machine is at rest already: the abort ends the program there.
  const bool stopped = lookahead_.abort(now) || waiting_;
  if (stopped) {
    // The path beyond the stop is gone: nothing more is read or appended.
    splice_.clear();
    source_done_ = true;
    dwell_s_ = resume_at_ = -1.0;
    next_stop_.reset();
    waiting_ = false;
  }
  return republish(stopped, now);
}

bool PathPlanner::republish(bool replanned, double now) {
  if (!replanned) return false;
  // What ends by `now` was not touched by the re-plan; the rest goes out again from the lookahead.
  while (!pieces_.empty() && pieces_.back().t_end() > now) pieces_.pop_back();
  published_until_ = pieces_.empty() ? now : pieces_.back().t_end();
  published_clock_ = now;
  clock_ = std::max(clock_, now);
  publish();
  return true;
}

void PathPlanner::release(std::size_t n_segments, std::size_t m_pieces) {
  for (; n_segments > 0 && !segments_.empty(); --n_segments) segments_.pop_front();
  for (; m_pieces > 0 && !pieces_.empty(); --m_pieces) pieces_.pop_front();
}

}  // namespace nurbsd::planner
