#pragma once
// The PathSource of a program file by its kind, for every tool that plans one (nurbs-plan, the daemon's
// job planner and dry run): a `.src` file (any case) is a KUKA KRL program (KrlInterpreter +
// krl::KrlPathSource, on a 6R machine only), anything else G-code (GcodeInterpreter + ProgramPathSource).

#include <cstddef>
#include <istream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "interp/InterpreterSettings.hpp"
#include "interp/ProgramCheck.hpp"
#include "interp/ProgramStops.hpp"
#include "interp/ToolTable.hpp"
#include "kinematics/MachineKinematics.hpp"
#include "planner/limits/MotionLimits.hpp"
#include "planner/orientation/OrientationMode.hpp"
#include "planner/trajectory/PathSource.hpp"

namespace nurbsd::interp {

enum class ProgramKind { gcode, krl };

ProgramKind program_kind(std::string_view file_name);

struct ProgramMachine {
  const InterpreterSettings* interpreter = nullptr;  // G-code's settings
  const kinematics::MachineKinematics* kinematics = nullptr;
  planner::MotionLimits limits;
  // A robot's joints at the start (KRL); empty: the inverse of start_machine with the machine's tool orientation.
  std::optional<kinematics::JointVector> start_joints;
  // A KRL program run from this line: the statements before it are interpreted, its motions there not
  // run (krl::KrlRobot::first_line). G-code's run from a line rewrites the program text instead.
  int krl_first_line = 0;
};

class ProgramSource final : public planner::PathSource {
 public:
  // Keeps references to program and machine. start_machine: where the tool stands (machine
  // coordinates; a robot with the machine's tool orientation there). Throws ProgramError at 1:1 for a
  // KRL program on a machine that is not a 6R, or whose start the robot cannot reach.
  ProgramSource(std::istream& program, const std::string& file_name, const ProgramMachine& machine,
                const Eigen::Vector3d& start_machine);
  ~ProgramSource() override;

  std::optional<planner::PathItem> next() override;
  // The tool orientation of a G-code program's moves on a robot (ProgramPathSource::set_orientation);
  // a KRL program gives its own, so there it changes nothing.
  void set_gcode_orientation(planner::OrientationMode mode, const Eigen::Quaterniond& tool);
  // A G-code program's machine codes become stops kept in `stops` (ProgramPathSource::keep_stops); a KRL
  // program has none.
  void keep_stops(ProgramStops& stops);

  ProgramKind kind() const { return kind_; }
  std::size_t blocks() const;  // blocks read
  std::size_t moves() const;   // moves that became curves
  // A G-code program's parameters a parameter file keeps (GcodeInterpreter::persistent_parameters),
  // as far as the interpreter has read; empty for KRL.
  std::optional<std::map<int, double>> persistent_parameters() const;
  // A G-code program's tool table as far as the interpreter has read (the machine's, with its
  // G10 L1/L10/L11); empty for KRL.
  std::optional<ToolTable> tool_table() const;

 private:
  struct Gcode;
  struct Krl;
  ProgramKind kind_;
  std::unique_ptr<Gcode> gcode_;
  std::unique_ptr<Krl> krl_;
};

// check_program for either kind: the interpreter over the whole program, without planning.
ProgramCheck check_program_file(std::istream& program, const std::string& file_name, const InterpreterSettings& settings);

}  // namespace nurbsd::interp
