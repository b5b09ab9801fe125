#include "tools/machine-file/OfflineMachineCodes.hpp"

namespace nurbsd::machine {

OfflineMachineCodes::OfflineMachineCodes(interp::ProgramStops& stops, const MachineFile& machine, bool resume_by_itself)
    : machine_(&machine), runner_(stops, {machine.optional_stop, resume_by_itself}) {
  if (machine.spindle) spindle_.emplace(*machine.spindle);
}

void OfflineMachineCodes::cycle(planner::PathPlanner& planner, double t) {
  runner_.advance(planner, t);
  const std::optional<ProgramWait>& wait = runner_.waiting();
  if (!spindle_) {
    // Without a spindle the program was refused any code that would wait for one.
    if (wait && wait->kind == interp::StopWait::spindle_at_speed) runner_.spindle_ready(planner, t);
    return;
  }
  spindle_->step(runner_.io().commanded_rpm(), machine_->limits.cycle_s);
  if (wait && wait->kind == interp::StopWait::spindle_at_speed &&
      spindle_at_speed(runner_.io().commanded_rpm(), spindle_->actual_rpm(), *machine_->spindle))
    runner_.spindle_ready(planner, t);
}

bool OfflineMachineCodes::waits_for_operator() const {
  const std::optional<ProgramWait>& wait = runner_.waiting();
  return wait && wait->kind != interp::StopWait::spindle_at_speed;
}

}  // namespace nurbsd::machine
