#pragma once
// LOAD's validation: the whole program is interpreted, planned with the machine's limits and
// interpolated cycle by cycle (as nurbs-plan does), and every setpoint is put through the
// machine's inverse kinematics (reachability, joint travel) and checked against the soft limits.
// Nothing moves; the first problem is reported at its source, file:line:col.
#include <cstddef>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "tools/machine-file/MachineFile.hpp"
#include "tools/machine-file/MachineIo.hpp"
#include "tools/nurbsd/ProgramPath.hpp"

namespace nurbsd::daemon {

struct DryRun {
  std::string error;  // empty when the program can run
  double length_mm = 0.0;
  double duration_s = 0.0;
  std::size_t cycles = 0;
  std::size_t blocks = 0;
  std::size_t moves = 0;
  // With a probe line: the last setpoint before that line's first (machine coordinates) and its speed.
  std::optional<Eigen::Vector3d> probe_point;
  std::optional<kinematics::JointVector> probe_joints;  // the joints there (as the loop solves them)
  double probe_speed_mm_s = 0.0;
  // With a probe line: what the machine codes before it command there (spindle, coolant, tool).
  machine::MachineIo probe_io;
  // The program commands the spindle, coolant, outputs or a tool, or stops for the operator.
  bool commands_machine = false;

  bool ok() const { return error.empty(); }
};

// start_machine: where the machine will start from (machine coordinates, mm); start_joints: a robot's
// joints there, where a KRL program starts (empty: the inverse of start_machine).
// probe_line > 0: fill probe_point / probe_speed_mm_s for where that line starts.
DryRun dry_run(const ProgramText& program, const machine::MachineFile& machine, const Eigen::Vector3d& start_machine,
               const std::optional<kinematics::JointVector>& start_joints = {}, std::int32_t probe_line = 0);

}  // namespace nurbsd::daemon
