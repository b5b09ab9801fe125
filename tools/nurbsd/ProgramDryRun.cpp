#include "tools/nurbsd/ProgramDryRun.hpp"

#include <sstream>

#include <fmt/format.h>

#include "planner/joints/SetpointJoints.hpp"
#include "planner/trajectory/PathError.hpp"
#include "tools/machine-file/ProgramTrajectory.hpp"
#include "tools/machine-file/OfflineMachineCodes.hpp"

namespace nurbsd::daemon {

DryRun dry_run(const ProgramText& program, const machine::MachineFile& machine, const Eigen::Vector3d& start_machine,
               const std::optional<kinematics::JointVector>& start_joints, std::int32_t probe_line) {
  DryRun result;
  {
    // The interpreter alone first: its errors come at once, without planning up to them. With what
    // the parameter and tool table files kept, as the job has it (a tool a G10 L1 of the last job added).
    std::istringstream text(program.text);
    const interp::ProgramCheck check = interp::check_program_file(
        text, program.name, machine::ProgramTrajectory::interpreter_at(machine, start_machine));
    if (!check.ok()) {
      result.error = check.error->what();
      return result;
    }
  }
  std::istringstream text(program.text);
  const kinematics::Kinematics& k = *machine.kinematics.kinematics;
  kinematics::JointVector q = kinematics::JointVector::Zero(k.joint_count()), solved = q, first = q;
  std::size_t blocks = 0, moves = 0;
  try {
    machine::ProgramTrajectory motion(text, program.name, machine, {start_machine, start_joints, program.krl_first_line});  // as the job runs it
    // The job's stops as the job has them; nobody presses resume here, and the spindle is its model.
    machine::OfflineMachineCodes codes(motion.stops(), machine, true);
    planner::PathSetpoint sp;
    bool seeded = false;
    Eigen::Vector3d last_point = start_machine;
    std::optional<kinematics::JointVector> last_joints = start_joints;
    double last_speed = 0.0;
    while (motion.next(sp)) {
      ++result.cycles;
      if (probe_line > 0 && !result.probe_point && sp.line >= probe_line) {
        result.probe_point = last_point;
        result.probe_joints = last_joints;
        result.probe_speed_mm_s = last_speed;
        result.probe_io = codes.runner().io();  // as the lines before left it
      }
      codes.cycle(motion.trajectory().planner(), sp.t);
      // The first point is solved from the zero seed; then each from the last, as the loop does.
      const kinematics::IkResult r =
          planner::setpoint_joints(sp, k, machine.kinematics.tool_orientation, seeded ? q : solved, solved);
      if (!r)
        return {fmt::format("{}:{}:1: the machine cannot reach ({:.3f}, {:.3f}, {:.3f}) mm: {}", program.name,
                            sp.line, sp.machine.x(), sp.machine.y(), sp.machine.z(), kinematics::describe(r, k))};
      // A joint move's setpoint is a point of its virtual line: the tool stands where its joints put it.
      last_point = sp.joint_move ? Eigen::Vector3d(k.forward(solved).translation()) : sp.machine;
      last_joints = solved;
      last_speed = sp.path.v;
      if (!seeded) first = solved;
      if (const auto beyond = machine.soft_limits.check(solved, first))
        return {fmt::format("{}:{}:1: {}", program.name, sp.line, machine.soft_limits.describe(*beyond, machine.kinematics))};
      q = solved;
      seeded = true;
      if (sp.last) result.duration_s = sp.t;
    }
    result.length_mm = motion.trajectory().planner().stats().path_length_mm;
    result.commands_machine = codes.runner().commanding_stops() > 0;
    blocks = motion.source().blocks();
    moves = motion.source().moves();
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
