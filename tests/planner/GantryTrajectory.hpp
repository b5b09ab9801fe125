#pragma once
// The shipped gantry's limits and a whole trajectory run through them, setpoint by setpoint: what
// the planner tests measure. Test-only.

#include <vector>

#include "planner/trajectory/Trajectory.hpp"

namespace nurbsd::planner::test {

inline MotionLimits gantry_limits() {
  MotionLimits l;  // 1 kHz, 0.005 mm, 250 mm/s, 1500 mm/s^2, 50000 mm/s^3
  l.axes = {AxisLimit{300, 3000}, AxisLimit{300, 3000}, AxisLimit{150, 2000}};
  return l;
}

inline std::vector<PathSetpoint> run_trajectory(PathSource& source) {
  PathPlannerOptions o;
  o.limits = gantry_limits();
  Trajectory trajectory(source, o, Eigen::Vector3d::Zero());
  std::vector<PathSetpoint> out;
  PathSetpoint sp;
  while (trajectory.next(sp)) out.push_back(sp);
  return out;
}

}  // namespace nurbsd::planner::test
