#pragma once
// A jog as a program the job planner runs from where the machine stands, so that it is planned,
// limited and stopped (feed hold, abort, override, the jerk-limited ramp) exactly as a program is:
//   gantry axis            G1 on that axis (G54, no tool offset) to the target
//   robot joint            KRL PTP with every other joint where it stands, $VEL_AXIS from the speed
//   robot X/Y/Z, base|tool KRL LIN along that axis of the base or the tool frame, orientation kept
// A continuous jog's target is the soft limit in its direction (a robot's Cartesian jog: the
// furthest reachable point, found by the caller); an incremental one's is here + distance, refused
// beyond the soft limit.
#include <Eigen/Geometry>
#include <optional>
#include <string>

#include "tools/machine-file/MachineFile.hpp"
#include "tools/nurbsd/JogCommand.hpp"
#include "tools/nurbsd/ProgramPath.hpp"

namespace nurbsd::daemon {

struct JogProgram {
  ProgramText program;
  std::string error;        // why the jog is refused (nothing moves)
  bool cartesian_robot = false;  // a robot's X/Y/Z jog: the caller finds the reachable length
  double length = 0.0;      // mm or deg: how far the target is
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();  // cartesian_robot: unit direction, base frame

  bool ok() const { return error.empty(); }
};

// q: the joints where the machine stands (rad / mm).
JogProgram jog_program(const JogCommand& jog, const machine::MachineFile& machine, const kinematics::JointVector& q);
// A robot's Cartesian jog of `length` mm along `direction` from the pose at q.
ProgramText robot_line_program(const machine::MachineFile& machine, const kinematics::JointVector& q,
                               const Eigen::Vector3d& direction, double length, double speed_mm_s);

}  // namespace nurbsd::daemon
