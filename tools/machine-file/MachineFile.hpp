#pragma once
// A machine file (machines/NAME.toml), parsed once (toml++) into the one typed description every
// part of nurbsd receives: the machine's name (also its DDS key) and kind, the planner's limits
// ([cycle], [path], and each axis's speed, acceleration and jerk from [[joints]]), the
// interpreter's settings ([work_offsets], [[tools]], [homes], [path].start_mm), the kinematics ([kinematics],
// [[joints]]), where the file has them, the bus and its drives ([bus], [[drives]]), and what the
// machine codes drive ([spindle], [io], [program]).
// Every error names the file, the line:column and key, and what was expected.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "tools/machine-file/MachineIo.hpp"
#include "hal/BusConfig.hpp"
#include "interp/InterpreterSettings.hpp"
#include "kinematics/MachineKinematics.hpp"
#include "planner/blending/LineRunFitter.hpp"
#include "planner/limits/MotionLimits.hpp"
#include "planner/orientation/OrientationMode.hpp"
#include "tools/machine-file/HomingPlan.hpp"
#include "tools/machine-file/KeptParameters.hpp"
#include "tools/machine-file/KeptToolTable.hpp"
#include "tools/machine-file/MachineFileError.hpp"
#include "tools/machine-file/SoftLimits.hpp"

namespace nurbsd::machine {

struct MachineFile {
  std::filesystem::path path;
  std::string name;  // the daemon's DDS key (it checks the characters)
  std::string kind;  // "gantry_xyz" | "serial_6r"
  double cycle_hz = 1000.0;
  planner::MotionLimits limits;          // cycle from [cycle].hz, the rest from [path] and [[joints]]
  planner::LineRunFitterOptions fit;     // tolerance from [path].fit_tolerance_mm
  interp::InterpreterSettings interpreter;
  // [interpreter].parameter_file: the offsets and homes kept from job to job; null: nothing kept.
  std::shared_ptr<KeptParameters> kept_parameters;
  // [interpreter].tool_table_file: the tool table kept from job to job; null: [[tools]] for every job.
  std::shared_ptr<KeptToolTable> kept_tools;
  kinematics::MachineKinematics kinematics;
  // A robot's tool orientation along G-code moves ([kinematics] orientation_mode).
  planner::OrientationMode orientation_mode = planner::OrientationMode::fixed_orient;
  std::optional<SpindleSettings> spindle;  // [spindle]; empty: no spindle
  IoSettings io;                           // [io]
  bool optional_stop = true;               // [program].optional_stop: M1 stops unless switched off
  // [bus] and [[drives]] (the daemon needs them; offline planning does not): empty without them.
  std::optional<hal::BusConfig> bus;
  // [[joints]] soft_min / soft_max, one per joint (the hard travel where not given).
  SoftLimits soft_limits;
  // [homing] (HomingPlan.hpp): none when the machine has no homing.
  std::optional<HomingPlan> homing;
};

// Throws MachineFileError.
MachineFile load_machine_file(const std::filesystem::path& file);

// Only `name`, `kind`, [kinematics] and [[joints]], for files that describe a machine's kinematics
// alone (machines/ur5.toml) and for tests; `source` names the text in errors and anchors the URDF.
// Throw MachineFileError.
kinematics::MachineKinematics load_machine_kinematics(const std::filesystem::path& file);
kinematics::MachineKinematics parse_machine_kinematics(std::string_view text, const std::filesystem::path& source);

}  // namespace nurbsd::machine
