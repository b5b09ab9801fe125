#pragma once
// The real-time side of a trajectory: every cycle, the time on the speed plan gives the path
// length, the segment holding it gives u through its parameter predictor (BlockInterpolator's
// stepping, chained across segments), and the curve gives the point. Reads what the planning side
// published and never changes it; allocates nothing, bounded work per cycle.

#include <Eigen/Core>
#include <cstddef>
#include <deque>
#include <optional>

#include "planner/trajectory/PlannedSegment.hpp"
#include "planner/lookahead/SpeedPlan.hpp"

namespace nurbsd::planner {

struct PathSetpoint {
  double t = 0.0;   // s since the start
  PathState path;   // s, v, a, j along the whole path
  Eigen::Vector3d machine = Eigen::Vector3d::Zero();  // mm, machine coordinates
  Eigen::Vector3d program = Eigen::Vector3d::Zero();  // mm, the block's program coordinates
  // Tool orientation of a segment that carries one (machine coordinates); empty: the machine's fixed one.
  std::optional<Eigen::Quaterniond> orientation;
  double angular_speed_rad_s = 0.0;  // of that orientation, at path speed v
  double fraction = 0.0;  // of the segment's length, s / L (a joint move's joints: joint_move->at(fraction))
  const JointMove* joint_move = nullptr;  // a joint-space move's (PTP), valid until the next step; null: Cartesian
  int line = 0;     // source line of the segment
  double feed_mm_s = 0.0;  // the segment's programmed feed (PlannedSegment::feed_mm_s)
  std::size_t segment = 0;       // PlannedSegment::index
  const Curve* curve = nullptr;  // the segment's curve, valid until the next step
  double u = 0.0;                // its parameter here
  bool last = false;  // the end of the program: at rest at its last point
};

class PathInterpolator {
 public:
  // Throws std::invalid_argument for cycle_s <= 0.
  PathInterpolator(double cycle_s, const Eigen::Vector3d& start_machine);

  // The next cycle's setpoint from what is published. Returns false, leaving out and the clock
  // alone, when the pieces do not reach the next cycle yet (starvation), unless `complete` says
  // nothing more will come: then the setpoints stay at the end, marked last.
  bool step(const std::deque<PlannedSegment>& segments, const SpeedPlan& pieces, bool complete, PathSetpoint& out);

  double time() const { return t_; }
  double cycle() const { return cycle_; }
  // Segments and pieces wholly behind the last setpoint: the planning side may free them.
  std::size_t segments_passed() const { return segment_; }
  std::size_t pieces_passed() const { return piece_; }
  // The planning side freed that many from the fronts: shift the indices.
  void forget(std::size_t segments, std::size_t pieces);

 private:
  double cycle_;
  double t_ = 0.0;
  std::size_t segment_ = 0;
  std::size_t piece_ = 0;
  PathSetpoint last_;
};

}  // namespace nurbsd::planner
