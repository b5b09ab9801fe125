#pragma once
// A program on a machine, cycle by cycle: the interpreter (G-code or KRL, by the file name) ->
// runs of short lines fitted as curves -> the lookahead planner -> the interpolator, with the
// machine's limits, kinematics (a robot's joint limits bound its path) and tool orientation.
// This is the one place the pipeline is assembled: nurbs-plan, the daemon's dry run (LOAD) and its
// jobs each run one, so an offline plan, a dry run and a job cannot differ. A G-code program's machine
// codes (spindle, coolant, tools, program stops) are stops of the path kept in stops(): whoever runs
// one runs a MachineCodeRunner on them too (OfflineMachineCodes offline), or waits stand for ever.
#include <istream>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "interp/ProgramSource.hpp"
#include "planner/blending/LineRunFitter.hpp"
#include "planner/trajectory/Trajectory.hpp"
#include "tools/machine-file/MachineFile.hpp"

namespace nurbsd::machine {

class ProgramTrajectory {
 public:
  struct Start {
    Eigen::Vector3d machine = Eigen::Vector3d::Zero();  // where the tool stands (machine coordinates, mm)
    // A robot's joints there, where a KRL program starts; empty: the inverse of `machine`.
    std::optional<kinematics::JointVector> joints;
    // A KRL program run from this line, from `joints` (interp::ProgramMachine::krl_first_line).
    int krl_first_line = 0;
  };
  struct Options {
    // false: a robot's Cartesian path only, as if its joints had no limits (nurbs-plan --no-joint-limits).
    bool joint_limits = true;
    // false: the machine codes neither stop the path nor wait (nurbs-plan --motion-only).
    bool machine_codes = true;
  };

  // Where a program starts when nothing else is known: [path].start_mm in the start work offset.
  static Start machine_start(const MachineFile& machine);
  // The machine's interpreter settings for a program starting with the tool at `machine_position`
  // (start_mm in G54 program coordinates): an axis its first move leaves out stays where it is,
  // and G91 counts from there, as on a controller. With what the parameter file and the tool table
  // file kept (offsets, homes, the selected system, tools).
  static interp::InterpreterSettings interpreter_at(const MachineFile& machine, const Eigen::Vector3d& machine_position);

  // Keeps references to program and machine. Throws interp::ProgramError (a KRL program on a
  // gantry, a start the robot cannot reach).
  ProgramTrajectory(std::istream& program, const std::string& name, const MachineFile& machine, const Start& start,
                    Options options);
  ProgramTrajectory(std::istream& program, const std::string& name, const MachineFile& machine, const Start& start)
      : ProgramTrajectory(program, name, machine, start, Options{}) {}
  ProgramTrajectory(const ProgramTrajectory&) = delete;
  ProgramTrajectory& operator=(const ProgramTrajectory&) = delete;

  // planner::Trajectory::next: throws interp::ProgramError for a bad program, planner::PathError
  // for a move the machine cannot follow.
  bool next(planner::PathSetpoint& out) { return trajectory_.next(out); }

  // Operator actions, time, and the planner's statistics.
  planner::Trajectory& trajectory() { return trajectory_; }
  const planner::Trajectory& trajectory() const { return trajectory_; }
  const interp::ProgramSource& source() const { return source_; }
  const planner::LineRunFitter& fitter() const { return fitter_; }
  // The program's machine codes, until the motion reaches them (MachineCodeRunner takes them).
  interp::ProgramStops& stops() { return stops_; }

 private:
  interp::InterpreterSettings interpreter_;  // the machine's, starting where the tool stands
  interp::ProgramMachine program_machine_;  // the source keeps a reference
  interp::ProgramStops stops_;
  interp::ProgramSource source_;
  planner::LineRunFitter fitter_;
  planner::Trajectory trajectory_;
};

}  // namespace nurbsd::machine
