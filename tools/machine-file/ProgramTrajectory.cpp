#include "tools/machine-file/ProgramTrajectory.hpp"

#include "interp/ProgramPathSource.hpp"

namespace nurbsd::machine {

namespace {

bool is_robot(const MachineFile& machine) { return machine.kinematics.kinematics->cartesian_dof() == 6; }

// A gantry's motors are its Cartesian axes, whose limits are already in MotionLimits::axes; a
// robot's joints bound its path through its kinematics, at the machine's fixed tool orientation.
planner::PathPlannerOptions planner_options(const MachineFile& machine, const ProgramTrajectory::Options& options) {
  planner::PathPlannerOptions o;
  o.limits = machine.limits;
  if (is_robot(machine) && options.joint_limits) {
    o.kinematics = machine.kinematics.kinematics.get();
    o.tool_orientation = machine.kinematics.tool_orientation;
  }
  return o;
}

// A robot's G-code moves carry the tool orientation of its orientation_mode.
interp::ProgramSource& with_tool_orientation(interp::ProgramSource& source, const MachineFile& machine) {
  if (is_robot(machine)) source.set_gcode_orientation(machine.orientation_mode, machine.kinematics.tool_orientation);
  return source;
}

}  // namespace

ProgramTrajectory::Start ProgramTrajectory::machine_start(const MachineFile& machine) {
  return {interp::start_position(machine.interpreter), {}};
}

ProgramTrajectory::ProgramTrajectory(std::istream& program, const std::string& name, const MachineFile& machine,
                                     const Start& start, Options options)
    : program_machine_{&machine.interpreter, &machine.kinematics, machine.limits, start.joints},
      source_(program, name, program_machine_, start.machine),
      fitter_(with_tool_orientation(source_, machine), machine.fit),
      trajectory_(fitter_, planner_options(machine, options), start.machine) {
  if (options.machine_codes) source_.keep_stops(stops_);
}

}  // namespace nurbsd::machine
