#pragma once
// nurbs-plan's CSV: one row per interpolation cycle. Columns: t (s), x y z (mm, the program's own
// coordinates), feed (mm/s along the path), line (source), mx my mz (machine coordinates), then
// per machine kind: a gantry's motor positions (motor_NAME, mm); a robot's tool orientation
// (qw qx qy qz, fixed for G-code) and joints j1..jN in degrees, from the kinematics.
// A joint move's rows (KRL PTP) give its joints and their forward kinematics (pose, x y z, mx my mz);
// their feed is the speed along the move's virtual path (planner/joints/JointMove.hpp), not the tool's.
// Positions carry 1e-9 mm so that finite differences of them are meaningful.
// With the spindle columns (--spindle-columns) three more end each row: spindle_rpm (commanded, M4
// negative), spindle_actual_rpm (the machine file's spindle model) and tool (in the spindle).

#include <ostream>
#include <string>

#include "kinematics/MachineKinematics.hpp"
#include "planner/trajectory/PathInterpolator.hpp"

namespace nurbsd::plan {

struct SpindleColumns {
  double spindle_rpm = 0.0;
  double spindle_actual_rpm = 0.0;
  int tool = 0;
};

class SetpointCsv {
 public:
  // Keeps references to out and machine.
  SetpointCsv(std::ostream& out, const kinematics::MachineKinematics& machine, bool spindle_columns = false);

  void write_header();
  // Throws std::runtime_error naming the joint when the kinematics cannot reach the point. spindle: the
  // spindle columns' values, written when the CSV has them.
  void write(const planner::PathSetpoint& setpoint, const SpindleColumns& spindle = {});

 private:
  std::ostream* out_;
  const kinematics::MachineKinematics* machine_;
  bool robot_;
  bool spindle_columns_;
  kinematics::JointVector q_;
  std::string row_;
};

}  // namespace nurbsd::plan
