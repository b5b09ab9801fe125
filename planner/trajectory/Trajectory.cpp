#include "planner/trajectory/Trajectory.hpp"

#include <stdexcept>

namespace nurbsd::planner {

Trajectory::Trajectory(PathSource& source, const PathPlannerOptions& options, const Eigen::Vector3d& start_machine)
    : planner_(source, options), interpolator_(options.limits.cycle_s, start_machine) {}

bool Trajectory::next(PathSetpoint& out) {
  if (ended_) return false;
  // An action re-plans from the interpolator's time: the lookahead keeps its plan from there on.
  planner_.keep_from(interpolator_.time());
  planner_.plan_until(interpolator_.time() + interpolator_.cycle());
  if (!interpolator_.step(planner_.segments(), planner_.pieces(), planner_.finished() || planner_.standing(), out))
    throw std::logic_error("trajectory: the planner did not reach the next cycle");
  const std::size_t segments = interpolator_.segments_passed(), pieces = interpolator_.pieces_passed();
  planner_.release(segments, pieces);
  interpolator_.forget(segments, pieces);
  // Standing at an operator stop is no end of the program.
  out.last = out.last && planner_.finished();
  ended_ = out.last;
  return true;
}

}  // namespace nurbsd::planner
