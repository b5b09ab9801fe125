#pragma once
// A program's whole motion, cycle by cycle: the PathPlanner (planning side) and the
// PathInterpolator (real-time side) run in one thread, the planner kept just far enough ahead.
// This is what nurbs-plan runs; the daemon runs the two sides on their own threads instead.
//
// Operator actions act where the last setpoint given stands, as the daemon's planning thread
// applies them at its interpolator's time: the setpoints before are never changed.

#include <Eigen/Core>

#include "planner/trajectory/PathInterpolator.hpp"
#include "planner/trajectory/PathPlanner.hpp"

namespace nurbsd::planner {

class Trajectory {
 public:
  // Keeps a reference to source. start_machine: where the machine stands before the first move.
  Trajectory(PathSource& source, const PathPlannerOptions& options, const Eigen::Vector3d& start_machine);

  // The next cycle's setpoint; false once the one marked last has been given. Throws what the
  // source throws (a bad program) and std::logic_error if the planner ever starves. While an
  // operator stop holds the machine (standing()), the setpoints stay where it came to rest.
  bool next(PathSetpoint& out);

  // Feed hold, resume, fastest stop along the path (the rest of the program is dropped) and feed
  // override 0..2, from time(); false when the lookahead refused (the motion goes on as planned).
  bool hold() { return planner_.hold(time()); }
  bool resume() { return planner_.resume(time()); }
  bool abort() { return planner_.abort(time()); }
  bool set_override(double factor) { return planner_.set_override(factor, time()); }

  // Time of the last setpoint given (0 before the first).
  double time() const { return interpolator_.time(); }
  // The machine has come to rest by a hold or an override of 0 (the last setpoint given is at the
  // end of the stop), and nothing is planned until an action lets it go on.
  bool standing() const { return planner_.standing() && interpolator_.time() >= planner_.published_until(); }
  const PathPlanner& planner() const { return planner_; }
  // For the stops: take_stop, release_stop (machine::MachineCodeRunner).
  PathPlanner& planner() { return planner_; }

 private:
  PathPlanner planner_;
  PathInterpolator interpolator_;
  bool ended_ = false;
};

}  // namespace nurbsd::planner
