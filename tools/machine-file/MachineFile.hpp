#pragma once
// A machine file (machines/NAME.toml) read once and handed out by section: the planner's limits
// ([cycle], [path], and each axis's speed, acceleration and jerk from [[joints]]), the interpreter's
// settings ([work_offsets], [tools], [path].start_mm) and the kinematics (kinematics factory).
// Every error names the file, the line:column and key, and what was expected.

#include <filesystem>
#include <string>

#include "interp/InterpreterSettings.hpp"
#include "kinematics/KinematicsFactory.hpp"
#include "planner/LineRunFitter.hpp"
#include "planner/MotionLimits.hpp"
#include "planner/OrientationMode.hpp"

namespace nurbsd::tools {

using kin::MachineFileError;

struct MachineFile {
  std::filesystem::path path;
  std::string name;
  std::string kind;
  double cycle_hz = 1000.0;
  planner::MotionLimits limits;          // cycle from [cycle].hz, the rest from [path] and [[joints]]
  planner::LineRunFitterOptions fit;     // tolerance from [path].fit_tolerance_mm
  interp::InterpreterSettings interpreter;
  kin::MachineKinematics kinematics;
  // A robot's tool orientation along G-code moves ([kinematics] orientation_mode).
  planner::OrientationMode orientation_mode = planner::OrientationMode::FixedOrient;
};

// Throws MachineFileError.
MachineFile load_machine_file(const std::filesystem::path& file);

}  // namespace nurbsd::tools
