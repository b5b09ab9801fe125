#include "tools/nurbsd/ProgramDryRun.hpp"

#include <sstream>

#include <fmt/format.h>

#include "interp/ProgramSource.hpp"
#include "planner/blending/LineRunFitter.hpp"
#include "planner/trajectory/PathError.hpp"
#include "planner/joints/SetpointJoints.hpp"
#include "planner/trajectory/Trajectory.hpp"
#include "tools/machine-file/MachinePlannerOptions.hpp"
#include "tools/machine-file/OfflineMachineCodes.hpp"

namespace nurbsd::daemon {

DryRun dry_run(const ProgramText& program, const machine::MachineFile& machine, const Eigen::Vector3d& start_machine,
               const std::optional<kinematics::JointVector>& start_joints) {
  DryRun result;
  {
    // The interpreter alone first: its errors come at once, without planning up to them.
    std::istringstream text(program.text);
    const interp::ProgramCheck check = interp::check_program_file(text, program.name, machine.interpreter);
    if (!check.ok()) {
      result.error = check.error->what();
      return result;
    }
  }
  std::istringstream text(program.text);
  const planner::PathPlannerOptions options = machine::planner_options(machine);
  const kinematics::Kinematics& k = *machine.kinematics.kinematics;
  kinematics::JointVector q = kinematics::JointVector::Zero(k.joint_count()), solved = q;
  std::size_t blocks = 0, moves = 0;
  try {
    interp::ProgramSource source(text, program.name, {&machine.interpreter, &machine.kinematics, machine.limits, start_joints},
                                 start_machine);
    machine::set_tool_orientation(source, machine);
    // The job's stops as the job has them; nobody presses resume here, and the spindle is its model.
    interp::ProgramStops stops;
    source.keep_stops(stops);
    machine::OfflineMachineCodes codes(stops, machine, true);
    planner::LineRunFitter fitter(source, machine.fit);  // as the job will run it
    planner::Trajectory trajectory(fitter, options, start_machine);
    planner::PathSetpoint sp;
    bool seeded = false;
    while (trajectory.next(sp)) {
      ++result.cycles;
      codes.cycle(trajectory.planner(), sp.t);
      // The first point is solved from the zero seed; then each from the last, as the loop does.
      const kinematics::IkResult r =
          planner::setpoint_joints(sp, k, machine.kinematics.tool_orientation, seeded ? q : solved, solved);
      if (!r)
        return {fmt::format("{}:{}:1: the machine cannot reach ({:.3f}, {:.3f}, {:.3f}) mm: {}", program.name,
                            sp.line, sp.machine.x(), sp.machine.y(), sp.machine.z(), kinematics::describe(r, k))};
      q = solved;
      seeded = true;
      if (sp.last) result.duration_s = sp.t;
    }
    result.length_mm = trajectory.planner().stats().path_length_mm;
    blocks = source.blocks();
    moves = source.moves();
  } catch (const planner::PathError& e) {
    // Found while planning, before any setpoint of that move: the move's line.
    result.error = fmt::format("{}:{}:1: {}", program.name, e.line(), e.what());
    return result;
  } catch (const std::exception& e) {
    // ProgramError says file:line:col itself; a planner refusal names what it refused.
    result.error = e.what();
    return result;
  }
  result.blocks = blocks;
  result.moves = moves;
  return result;
}

}  // namespace nurbsd::daemon
