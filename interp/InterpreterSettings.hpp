#pragma once
// What the interpreter needs to know about the machine, filled from the machine file by the
// tool that runs it: work offsets, tool lengths, where the program starts, the machine codes it offers.

#include <Eigen/Core>
#include <map>
#include <optional>

#include "interp/MachineCodeSettings.hpp"

namespace nurbsd::interp {

struct InterpreterSettings {
  // G54..G59 origins in machine coordinates (mm), keyed 54..59. Selecting one that is not
  // here is an error; G54 is active at the start.
  std::map<int, Eigen::Vector3d> work_offsets{{54, Eigen::Vector3d::Zero()}};
  // Tool number -> tool length (mm) for G43 H; tool 0 is "no tool" and always has length 0.
  std::map<int, double> tool_lengths_mm;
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
};

}  // namespace nurbsd::interp
