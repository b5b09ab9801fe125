#pragma once
// A machine file (machines/NAME.toml) read once and handed out by section: the planner's limits
// ([cycle], [path], and each axis's speed, acceleration and jerk from [[joints]]), the interpreter's
// settings ([work_offsets], [tools], [path].start_mm), the kinematics (kinematics factory), and what
// the machine codes drive ([spindle], [io], [program]).
// Every error names the file, the line:column and key, and what was expected.

#include <filesystem>
#include <string>

#include "MachineIo.hpp"
#include "interp/InterpreterSettings.hpp"
#include "kinematics/KinematicsFactory.hpp"
#include "planner/blending/LineRunFitter.hpp"
#include "planner/limits/MotionLimits.hpp"
#include "planner/orientation/OrientationMode.hpp"

namespace nurbsd::machine {

using kinematics::MachineFileError;

struct MachineFile {
  std::filesystem::path path;
  std::string name;
  std::string kind;
  double cycle_hz = 1000.0;
  planner::MotionLimits limits;          // cycle from [cycle].hz, the rest from [path] and [[joints]]
  planner::LineRunFitterOptions fit;     // tolerance from [path].fit_tolerance_mm
  interp::InterpreterSettings interpreter;
  kinematics::MachineKinematics kinematics;
  // A robot's tool orientation along G-code moves ([kinematics] orientation_mode).
  planner::OrientationMode orientation_mode = planner::OrientationMode::fixed_orient;
  std::optional<SpindleSettings> spindle;  // [spindle]; empty: no spindle
  IoSettings io;                           // [io]
  bool optional_stop = true;               // [program].optional_stop: M1 stops unless switched off
};

// Throws MachineFileError.
MachineFile load_machine_file(const std::filesystem::path& file);

}  // namespace nurbsd::machine
