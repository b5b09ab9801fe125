#include "tools/machine-file/ProgramTrajectory.hpp"

#include "interp/ParameterTable.hpp"
#include "interp/ProgramPathSource.hpp"
#include "interp/WorkCoordinates.hpp"

namespace nurbsd::machine {

namespace {

bool is_robot(const MachineFile& machine) { return machine.kinematics.kinematics->cartesian_dof() == 6; }

// A gantry's motors are its Cartesian axes, whose limits are already in MotionLimits::axes; a
// robot's joints bound its path through its kinematics, at the machine's fixed tool orientation.
// A KRL program starts from the robot's joints as they stand (its drives' counts), so its first
// motion starts from the orientation they give, not the nominal one.
planner::PathPlannerOptions planner_options(const MachineFile& machine, const std::string& name,
                                            const ProgramTrajectory::Start& start, const ProgramTrajectory::Options& options) {
  planner::PathPlannerOptions o;
  o.limits = machine.limits;
  if (is_robot(machine) && options.joint_limits) {
    o.kinematics = machine.kinematics.kinematics.get();
    o.tool_orientation = machine.kinematics.tool_orientation;
    if (start.joints && interp::program_kind(name) == interp::ProgramKind::krl)
      o.tool_orientation = Eigen::Quaterniond(o.kinematics->forward(*start.joints).linear()).normalized();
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

interp::InterpreterSettings ProgramTrajectory::interpreter_at(const MachineFile& machine,
                                                            const Eigen::Vector3d& machine_position) {
  interp::InterpreterSettings settings = machine.interpreter;
  if (machine.kept_parameters) settings.parameters = machine.kept_parameters->values();
  if (machine.kept_tools) settings.tools = machine.kept_tools->tools();
  // G54 as the interpreter will start in it: the machine file's origin, then what the parameter
  // file kept (G10 L2 P1, G92) over it.
  interp::ParameterTable table;
  interp::WorkCoordinates coords(table, settings.parameter_unit_mm);
  if (const auto g54 = settings.work_offsets.find(54); g54 != settings.work_offsets.end()) coords.set_origin(1, g54->second);
  for (const auto& [index, value] : settings.parameters)
    if (interp::ParameterTable::valid(index)) table.set(index, value);
  settings.start_mm = coords.to_program_in(1, machine_position);
  return settings;
}

ProgramTrajectory::ProgramTrajectory(std::istream& program, const std::string& name, const MachineFile& machine,
                                     const Start& start, Options options)
    : interpreter_(interpreter_at(machine, start.machine)),
      program_machine_{&interpreter_, &machine.kinematics, machine.limits, start.joints, start.krl_first_line},
      source_(program, name, program_machine_, start.machine),
      fitter_(with_tool_orientation(source_, machine), machine.fit),
      trajectory_(fitter_, planner_options(machine, name, start, options), start.machine) {
  if (options.machine_codes) source_.keep_stops(stops_);
}

}  // namespace nurbsd::machine
