#pragma once
// The path planner's options and the tool orientation of G-code moves for a machine, the same for nurbs-plan, the daemon's dry run and its
// jobs: the machine file's limits, and on a robot its kinematics and fixed tool orientation, so that
// the joints' limits bound the path (a gantry's motors are its Cartesian axes: their limits are
// already in MotionLimits::axes).

#include "MachineFile.hpp"
#include "interp/ProgramSource.hpp"
#include "planner/trajectory/PathPlanner.hpp"

namespace nurbsd::machine {

// Keeps a reference to machine's kinematics in the result.
inline planner::PathPlannerOptions planner_options(const MachineFile& machine) {
  planner::PathPlannerOptions o;
  o.limits = machine.limits;
  if (machine.kinematics.kinematics->cartesian_dof() == 6) {
    o.kinematics = machine.kinematics.kinematics.get();
    o.tool_orientation = machine.kinematics.tool_orientation;
  }
  return o;
}

// A robot's G-code moves carry the tool orientation its orientation_mode gives.
inline void set_tool_orientation(interp::ProgramSource& source, const MachineFile& machine) {
  if (machine.kinematics.kinematics->cartesian_dof() == 6)
    source.set_gcode_orientation(machine.orientation_mode, machine.kinematics.tool_orientation);
}

}  // namespace nurbsd::machine
