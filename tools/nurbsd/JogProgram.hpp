#pragma once
// A jog as a program the job planner runs from where the machine stands, so that it is planned,
// limited and stopped (feed hold, abort, override, the jerk-limited ramp) exactly as a program is:
//   gantry axis            G1 on that axis (G54, no tool offset) to the target
//   robot joint            KRL PTP with every other joint where it stands, $VEL_AXIS from the speed
//   robot X/Y/Z, base|tool KRL LIN along that axis of the base or the tool frame, orientation kept
//   robot A/B/C, base|tool KRL LIN to the tool point where it stands, turned about Z/Y/X of the base
//                          or the tool frame (KUKA's A B C order): a turn on the spot, within
//                          $VEL.ORI1/2 = SPEED, the orientation acceleration lowered to what the
//                          joints have here ($ACC.ORI1/2), and the joints' limits; refused near a
//                          singularity, where that is under a tenth of the machine's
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
  bool cartesian_robot = false;  // a robot's X/Y/Z or A/B/C jog: the caller finds the reachable length
  bool turn = false;        // A/B/C: direction is the axis the tool turns about (right hand), length deg
  double turn_accel_deg_s2 = 0.0;  // A/B/C: the turn's acceleration ($ACC.ORI), what the joints allow here
  double length = 0.0;      // mm or deg: how far the target is
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();  // cartesian_robot: unit direction, base frame

  bool ok() const { return error.empty(); }
};

// q: the joints where the machine stands (rad / mm).
JogProgram jog_program(const JogCommand& jog, const machine::MachineFile& machine, const kinematics::JointVector& q);
// A robot's Cartesian jog of `length` mm along `direction` from the pose at q.
ProgramText robot_line_program(const machine::MachineFile& machine, const kinematics::JointVector& q,
                               const Eigen::Vector3d& direction, double length, double speed_mm_s);
// A robot's turn of the tool by `angle_deg` (< 180) about `axis` (base frame) through the tool point at q.
ProgramText robot_turn_program(const machine::MachineFile& machine, const kinematics::JointVector& q,
                               const Eigen::Vector3d& axis, double angle_deg, double speed_deg_s, double accel_deg_s2);
// The largest turn one A/B/C jog makes (a turn takes the shorter way round), deg.
inline constexpr double max_jog_turn_deg = 179.0;

}  // namespace nurbsd::daemon
