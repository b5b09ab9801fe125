#include "tools/nurbsd/ProgramDryRun.hpp"

#include <sstream>

#include <fmt/format.h>

#include "interp/GcodeInterpreter.hpp"
#include "interp/ProgramCheck.hpp"
#include "interp/ProgramPathSource.hpp"
#include "planner/LineRunFitter.hpp"
#include "planner/PathError.hpp"
#include "planner/Trajectory.hpp"
#include "tools/machine-file/MachinePlannerOptions.hpp"

namespace nurbsd {

DryRun dry_run(const ProgramText& program, const tools::MachineFile& machine, const Eigen::Vector3d& start_machine) {
  DryRun result;
  {
    // The interpreter alone first: its errors come at once, without planning up to them.
    std::istringstream text(program.text);
    const interp::ProgramCheck check = interp::check_program(text, program.name, machine.interpreter);
    if (!check.ok()) {
      result.error = check.error->what();
      return result;
    }
  }
  std::istringstream text(program.text);
  interp::GcodeInterpreter interpreter(text, program.name, machine.interpreter);
  interp::ProgramPathSource source(interpreter, start_machine);
  tools::set_tool_orientation(source, machine);
  planner::LineRunFitter fitter(source, machine.fit);  // as the job will run it
  const planner::PathPlannerOptions options = tools::planner_options(machine);
  const kin::Kinematics& k = *machine.kinematics.kinematics;
  kin::JointVector q = kin::JointVector::Zero(k.joint_count()), solved = q;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  try {
    planner::Trajectory trajectory(fitter, options, start_machine);
    planner::PathSetpoint sp;
    bool seeded = false;
    while (trajectory.next(sp)) {
      ++result.cycles;
      pose.translation() = sp.machine;
      pose.linear() = sp.orientation.value_or(machine.kinematics.tool_orientation).toRotationMatrix();
      // The first point is solved from the zero seed; then each from the last, as the loop does.
      const kin::IkResult r = k.inverse(pose, seeded ? q : solved, solved);
      if (!r)
        return {fmt::format("{}:{}:1: the machine cannot reach ({:.3f}, {:.3f}, {:.3f}) mm: {}", program.name,
                            sp.line, sp.machine.x(), sp.machine.y(), sp.machine.z(), kin::describe(r, k))};
      q = solved;
      seeded = true;
      if (sp.last) result.duration_s = sp.t;
    }
    result.length_mm = trajectory.planner().stats().path_length_mm;
  } catch (const planner::PathError& e) {
    // Found while planning, before any setpoint of that move: the move's line.
    result.error = fmt::format("{}:{}:1: {}", program.name, e.line(), e.what());
    return result;
  } catch (const std::exception& e) {
    // ProgramError says file:line:col itself; a planner refusal names what it refused.
    result.error = e.what();
    return result;
  }
  result.blocks = source.blocks();
  result.moves = source.moves();
  return result;
}

}  // namespace nurbsd
