#include "tools/nurbsd/KrlRunFromLine.hpp"

#include <sstream>

#include <fmt/format.h>

#include "interp/ProgramError.hpp"
#include "interp/ProgramSource.hpp"
#include "interp/krl/KrlLineSelection.hpp"
#include "interp/krl/KukaFrame.hpp"

namespace nurbsd::daemon {

std::string krl_line_refusal(const ProgramText& program, int line) {
  try {
    return interp::krl::select_krl_line(program.text, program.name, line).error;
  } catch (const interp::ProgramError& e) {
    return e.what();
  }
}

namespace {

// Where the motion before the line ends as programmed (its last item's end, machine coordinates, the
// kinematics' tool frame): a C_DIS blends past it, and line N's own path starts there.
std::optional<Eigen::Isometry3d> programmed_end_before(const ProgramText& program, int line, const machine::MachineFile& machine,
                                                       const machine::ProgramTrajectory::Start& origin) {
  std::istringstream text(program.text);
  const interp::ProgramMachine robot{&machine.interpreter, &machine.kinematics, machine.limits, origin.joints};
  interp::ProgramSource source(text, program.name, robot, origin.machine);
  std::optional<Eigen::Isometry3d> end;
  while (std::optional<planner::PathItem> item = source.next()) {
    if (item->line >= line) break;
    if (!item->curve || !item->orientation || item->joint_move) continue;  // a stop; a PTP ends at rest anyway
    const planner::Curve& c = *item->curve;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = c.point(item->turn_on_spot ? c.u_begin() : c.u_end());
    pose.linear() = item->orientation->orientation(1.0, c.derivatives(c.u_end(), 3)).toRotationMatrix();
    end = pose;
  }
  return end;
}

}  // namespace

RunFromLine run_from_krl_line(const ProgramText& program, int line, const machine::MachineFile& machine,
                              const machine::ProgramTrajectory::Start& origin, const DryRun& full) {
  RunFromLine r;
  if (!full.ok()) {
    r.error = full.error;
    return r;
  }
  if (!full.probe_point || !full.probe_joints) {
    r.error = fmt::format("start at line {}: the program's motion ends before it", line);
    return r;
  }
  const kinematics::Kinematics& k = *machine.kinematics.kinematics;
  kinematics::JointVector q = *full.probe_joints;
  r.point = *full.probe_point;
  // At rest there, as the executor judges it (MotionJobExecutor::start_at): below j T^2 mm/s.
  const double T = machine.limits.cycle_s;
  const bool at_rest = full.probe_speed_mm_s <= machine.limits.max_jerk_mm_s3 * T * T;
  std::optional<Eigen::Isometry3d> end;
  try {
    if (!at_rest) end = programmed_end_before(program, line, machine, origin);
  } catch (const std::exception& e) {
    r.error = e.what();
    return r;
  }
  if (end) {
    // Blended past (C_DIS): line N from rest at its programmed start, in the branch the run passes near it.
    kinematics::JointVector corner(q.size());
    if (const kinematics::IkResult ik = k.inverse(*end, q, corner); !ik) {
      r.error = fmt::format("start at line {}: the robot cannot reach the start of its motion: {}", line,
                            kinematics::describe(ik, k));
      return r;
    }
    q = corner;
    r.point = end->translation();
  }
  r.joints = q;
  std::string shares, axes, shown;
  for (int j = 0; j < k.joint_count(); ++j) {
    const double value = kinematics::to_user_units(k.joints()[std::size_t(j)], q[j]);
    shares += fmt::format("$VEL_AXIS[{0}] = {1:g}\n$ACC_AXIS[{0}] = {1:g}\n", j + 1, approach_share_pct);
    axes += fmt::format("{}A{} {:.9f}", j ? ", " : "", j + 1, value);
    shown += fmt::format("{}A{} {:.3f}", j ? " " : "", j + 1, value);
  }
  r.approach = {"approach.src", {}, fmt::format("DEF approach()\n{}PTP {{{}}}\nEND\n", shares, axes)};
  // KRL's A B C are of KUKA's tool frame (X along the tool): the kinematics' tool Z (RobotPath.hpp).
  const Eigen::Isometry3d pose = k.forward(q);
  const Eigen::Vector3d abc = interp::krl::abc_deg_of(
      pose.linear() * Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix());
  r.approach_summary = fmt::format(
      "PTP at {:g} % of the joints' speed and acceleration to {} deg (the tool at X {:.3f} Y {:.3f} Z {:.3f} mm, "
      "A {:.3f} B {:.3f} C {:.3f} deg in the robot's base)",
      approach_share_pct, shown, r.point.x(), r.point.y(), r.point.z(), abc.x(), abc.y(), abc.z());
  r.program = program;
  r.program.krl_first_line = line;
  return r;
}

}  // namespace nurbsd::daemon
