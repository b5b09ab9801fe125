#pragma once
// What the interpreter needs to know about the machine, filled from the machine file by the
// tool that runs it: work offsets, the tool table, the stored home positions, the parameters a
// previous job left, where the program starts, the limits that stop a program that would not end,
// and the machine codes it offers.

#include <Eigen/Core>
#include <map>
#include <optional>

#include "interp/ControlFlow.hpp"
#include "interp/MachineCodeSettings.hpp"
#include "interp/SubroutinePath.hpp"
#include "interp/ToolTable.hpp"

namespace nurbsd::interp {

struct InterpreterSettings {
  // G54..G59 origins in machine coordinates (mm), keyed 54..59 (and 591..593 for G59.1..G59.3).
  // G54 is active at the start. Parameters below, where given, take precedence (G10 L2 of a
  // previous job).
  std::map<int, Eigen::Vector3d> work_offsets{{54, Eigen::Vector3d::Zero()}};
  ToolTable tools;
  // G28 and G30's stored positions (machine coordinates, mm) until G28.1/G30.1 stores others.
  Eigen::Vector3d g28_home_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d g30_home_mm = Eigen::Vector3d::Zero();
  // Numbered parameters kept from the previous job (the daemon's parameter file): they override
  // the machine-file values above for the offsets and homes they hold.
  std::map<int, double> parameters;
  // G64 without P (and the start of a program, which is in G64): corners are blended within this,
  // mm; 0 passes them unblended, at the junction's speed limit. The machine file's
  // [path].blend_tolerance_mm for G64 without P; by default 0: corners passed at the speed the
  // junction allows (dense CAM runs are fitted instead), never an unbounded blend.
  double blend_tolerance_mm = 0.0;
  // Position before the first move, in G54 program coordinates (mm).
  Eigen::Vector3d start_mm = Eigen::Vector3d::Zero();
  // Some post-processors write G6.2 P as the degree; with this set, P is degree and order = P + 1.
  bool nurbs_p_is_degree = false;
  // Block delete switch: lines starting with `/` are skipped when set.
  bool block_delete = true;
  // The machine's spindle, coolant and outputs, against which the program's machine codes are checked
  // (MachineCodeCheck); empty, as for the interpreter alone: they are read and not checked.
  std::optional<MachineCodeSettings> machine_codes;
  ControlLimits limits;
  // Where a subroutine the program does not define is looked for (`<name>.ngc`): the machine file's
  // [interpreter].subroutine_path; empty: only the program's own subroutines.
  SubroutinePath subroutine_path;
  // The unit of the numbered parameters that hold lengths (offsets, homes, the tool in the
  // spindle): the machine's, mm. LinuxCNC's standalone interpreter keeps them in inches (25.4).
  double parameter_unit_mm = 1.0;
};

}  // namespace nurbsd::interp
