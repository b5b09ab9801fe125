#include "tools/nurbsd/ProgramDryRun.hpp"

#include <sstream>

#include <fmt/format.h>

#include "interp/ProgramSource.hpp"
#include "planner/blending/LineRunFitter.hpp"
#include "planner/trajectory/PathError.hpp"
#include "planner/joints/SetpointJoints.hpp"
#include "planner/trajectory/Trajectory.hpp"
#include "tools/machine-file/MachinePlannerOptions.hpp"

namespace nurbsd::daemon {

interp::InterpreterSettings settings_at(const machine::MachineFile& machine, const Eigen::Vector3d& start_machine) {
  interp::InterpreterSettings settings = machine.interpreter;
  const auto g54 = settings.work_offsets.find(54);
  settings.start_mm = start_machine - (g54 == settings.work_offsets.end() ? Eigen::Vector3d::Zero() : g54->second);
  return settings;
}

planner::PathPlannerOptions planner_options_at(const machine::MachineFile& machine, const ProgramText& program,
                                               const std::optional<kinematics::JointVector>& start_joints) {
  planner::PathPlannerOptions options = machine::planner_options(machine);
  if (options.kinematics && start_joints && interp::program_kind(program.name) == interp::ProgramKind::krl)
    options.tool_orientation = Eigen::Quaterniond(options.kinematics->forward(*start_joints).linear()).normalized();
  return options;
}

DryRun dry_run(const ProgramText& program, const machine::MachineFile& machine, const Eigen::Vector3d& start_machine,
               const std::optional<kinematics::JointVector>& start_joints, std::int32_t probe_line) {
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
  const planner::PathPlannerOptions options = planner_options_at(machine, program, start_joints);
  const kinematics::Kinematics& k = *machine.kinematics.kinematics;
  kinematics::JointVector q = kinematics::JointVector::Zero(k.joint_count()), solved = q, first = q;
  std::size_t blocks = 0, moves = 0;
  try {
    const interp::InterpreterSettings settings = settings_at(machine, start_machine);
    interp::ProgramSource source(text, program.name, {&settings, &machine.kinematics, machine.limits, start_joints},
                                 start_machine);
    machine::set_tool_orientation(source, machine);
    planner::LineRunFitter fitter(source, machine.fit);  // as the job will run it
    planner::Trajectory trajectory(fitter, options, start_machine);
    planner::PathSetpoint sp;
    bool seeded = false;
    Eigen::Vector3d last_point = start_machine;
    double last_speed = 0.0;
    while (trajectory.next(sp)) {
      ++result.cycles;
      if (probe_line > 0 && !result.probe_point && sp.line >= probe_line) {
        result.probe_point = last_point;
        result.probe_speed_mm_s = last_speed;
      }
      last_point = sp.machine;
      last_speed = sp.path.v;
      // The first point is solved from the zero seed; then each from the last, as the loop does.
      const kinematics::IkResult r =
          planner::setpoint_joints(sp, k, machine.kinematics.tool_orientation, seeded ? q : solved, solved);
      if (!r)
        return {fmt::format("{}:{}:1: the machine cannot reach ({:.3f}, {:.3f}, {:.3f}) mm: {}", program.name,
                            sp.line, sp.machine.x(), sp.machine.y(), sp.machine.z(), kinematics::describe(r, k))};
      if (!seeded) first = solved;
      if (const auto beyond = machine.soft_limits.check(solved, first))
        return {fmt::format("{}:{}:1: {}", program.name, sp.line, machine.soft_limits.describe(*beyond, machine.kinematics))};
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
