#pragma once
// The planning side of a trajectory: pulls moves from a PathSource, splits each at the corners inside
// its curve (InnerCornerSplit), joins each to the next (CornerSplice: a G64 P blend, the junction speed
// limit, or a stop for G61, a dwell, the end), gives every segment its speed limits (CurveSpeedLimit),
// feeds them to the LookaheadPlanner and publishes what the interpolator may run: the segments, and the
// speed-plan pieces that no later re-plan can change.
//
// The planner runs on its own clock ahead of the interpolator: plan_until(t) re-plans in steps
// of plan_step_s until every piece up to t is final (a piece is final once the lookahead has been
// re-planned at a time past its end). The daemon runs this on the planning thread and moves
// segments() and pieces() through lock-free queues; nurbs-plan runs both sides in one thread.

#include <cstddef>
#include <deque>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "kinematics/Kinematics.hpp"
#include "planner/joints/JointSpeedLimit.hpp"
#include "planner/blending/CornerSplice.hpp"
#include "planner/lookahead/LookaheadPlanner.hpp"
#include "planner/limits/MotionLimits.hpp"
#include "planner/trajectory/PathSource.hpp"
#include "planner/trajectory/PlannedSegment.hpp"

namespace nurbsd::planner {

struct PathPlannerOptions {
  MotionLimits limits;
  double plan_step_s = 0.02;  // planning clock step between re-plans
  std::size_t min_window_segments = 200;
  // The machine's kinematics (kept by reference) when its joints' limits bound the path
  // (JointSpeedLimit: slowed where a joint would pass its speed or acceleration, PathError where
  // the path leaves the workspace or travel or meets a singularity); null: the Cartesian limits only.
  const kinematics::Kinematics* kinematics = nullptr;
  Eigen::Quaterniond tool_orientation = Eigen::Quaterniond::Identity();  // of moves without their own
};

// A stop of the path as planned: the plan time the machine comes to rest there, and what its item
// said of it (PathItem::event, ::wait).
struct PlannedStop {
  double t = 0.0;
  std::uint64_t event = 0;
  int line = 0;
  bool wait = false;
};

struct PathPlannerStats {
  std::size_t items = 0;        // items pulled from the source (moves and stops)
  std::size_t segments = 0;     // segments planned: moves, the pieces blends leave of them, blends
  std::size_t blends = 0;       // corners replaced by a G64 P / C_DIS blend
  std::size_t replans = 0;
  std::size_t failed_replans = 0;  // re-plans the lookahead refused or failed in (its previous plan stood)
  std::string first_failure;       // what the first failed one said, if it threw
  double path_length_mm = 0.0;
};

class PathPlanner {
 public:
  // Throws std::invalid_argument when options.limits fail check_limits.
  PathPlanner(PathSource& source, const PathPlannerOptions& options);

  // Plans until the published pieces reach time t or the program's end.
  void plan_until(double t);
  // Everything is read, planned and published.
  bool finished() const { return finished_; }
  // End of the published pieces (s, plan clock).
  double published_until() const { return published_until_; }

  const std::deque<PlannedSegment>& segments() const { return segments_; }
  const SpeedPlan& pieces() const { return pieces_; }
  // The interpolator is done with the first n segments and m pieces: free them here, off the
  // real-time path.
  void release(std::size_t n_segments, std::size_t m_pieces);

  const PathPlannerStats& stats() const { return stats_; }
  // The feed override in effect (set_override).
  double override_factor() const { return lookahead_.override_factor(); }

  // Operator actions at plan time `now`, where an interpolator running on the planning thread
  // stands (the daemon hands its setpoints on): the lookahead re-plans from `now` (feed hold,
  // resume, fastest stop along the path, feed override 0..2) and the pieces published past `now`
  // are published again. False when the lookahead refused; the old plan stands then.
  bool hold(double now);
  bool resume(double now);
  bool abort(double now);
  bool set_override(double factor, double now);
  // The interpolator is at plan time t: the lookahead keeps its plan from t on, for the actions.
  void keep_from(double t) { keep_from_ = t; }
  // The plan ends at rest and stays there until an action (a hold, an override of 0, a stop that
  // waits): nothing more is published, and an interpolator should stand at its end rather than starve.
  bool standing() const;

  // Stops of items with an event or a wait, in path order, once planned: the first whose rest
  // begins by plan time t, taken out; empty when there is none.
  std::optional<PlannedStop> take_stop(double t);
  // The plan stands at a stop that waits (PathItem::wait): nothing more is read or planned until
  // release_stop(now) lets the motion go on from `now` (>= the time it came to rest).
  bool waiting() const { return waiting_; }
  void release_stop(double now);

 private:
  void replan();
  void pull();
  void add(PathItem& item);
  // The last move ends at rest (a stop, a dwell, the end).
  void flush_pending();
  void append_spliced();
  // On a robot: the junction into seg (whose joint limits were just measured) from the step of the
  // joints' rates there, onto the last segment the lookahead has.
  void limit_joint_junction(const PlannedSegment& seg);
  void publish();
  bool republish(bool replanned, double now);
  // A hold or an override of 0 stops the motion until the operator lets it go on.
  bool operator_stop() const;

  PathSource* source_;
  std::optional<PlannedStop> next_stop_;  // read, until the machine rests there
  std::deque<PlannedStop> stops_;         // planned, until taken
  bool waiting_ = false;
  PathPlannerOptions options_;
  LookaheadPlanner lookahead_;
  std::optional<JointSpeedLimit> joints_;  // with options.kinematics
  // The joint rates where the last segment appended ends (none after a joint move).
  std::optional<JointRates> joint_exit_;
  std::deque<PlannedSegment> segments_;
  SpeedPlan pieces_;
  // Moves into segments, corners into blends; holds the last move until the next shows its junction.
  CornerSplice splice_;
  std::vector<SplicedSegment> spliced_;  // what it gave out, before the lookahead has it
  double s_next_ = 0.0;         // path length at the end of everything appended
  double clock_ = 0.0;          // planning clock
  double dwell_s_ = -1.0;       // >= 0: a stop of that long waits for the motion to end
  double resume_at_ = -1.0;     // plan clock at which motion goes on after a stop
  double published_until_ = 0.0;
  double published_clock_ = -1.0;  // clock of the last publication
  double keep_from_ = std::numeric_limits<double>::infinity();  // see keep_from()
  static constexpr std::size_t max_failed_in_a_row = 1000;
  std::size_t failed_in_a_row_ = 0;
  bool source_done_ = false;
  bool finished_ = false;
  PathPlannerStats stats_;
};

}  // namespace nurbsd::planner
