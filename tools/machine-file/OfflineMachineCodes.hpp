#pragma once
// The machine codes of a program planned offline (nurbs-plan, the daemon's dry run): the runner with
// the machine file's spindle model in place of the drive, so that a cut waits for the spindle as long
// as the real one would take to come up to speed. Operator stops wait for a resume, or not at all in
// a dry run (resume_by_itself).

#include <optional>

#include "tools/machine-file/MachineCodeRunner.hpp"
#include "tools/machine-file/MachineFile.hpp"

namespace nurbsd::machine {

class OfflineMachineCodes {
 public:
  // Keeps references to stops and machine.
  OfflineMachineCodes(interp::ProgramStops& stops, const MachineFile& machine, bool resume_by_itself);

  // After the setpoint at plan time t: the stops reached apply, the spindle model runs one cycle, and a
  // wait for it ends once the model is at speed.
  void cycle(planner::PathPlanner& planner, double t);

  MachineCodeRunner& runner() { return runner_; }
  const MachineCodeRunner& runner() const { return runner_; }
  double spindle_actual_rpm() const { return spindle_ ? spindle_->actual_rpm() : 0.0; }
  // The motion stands at a stop only the operator ends.
  bool waits_for_operator() const;

 private:
  const MachineFile* machine_;
  MachineCodeRunner runner_;
  std::optional<SpindleModel> spindle_;
};

}  // namespace nurbsd::machine
