#include "SetpointCsv.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include "planner/joints/SetpointJoints.hpp"

namespace nurbsd::plan {

SetpointCsv::SetpointCsv(std::ostream& out, const kinematics::MachineKinematics& machine, bool spindle_columns)
    : out_(&out), machine_(&machine), robot_(machine.kinematics->cartesian_dof() == 6), spindle_columns_(spindle_columns) {
  q_ = kinematics::JointVector::Zero(machine.kinematics->joint_count());
}

void SetpointCsv::write_header() {
  std::string h = "t,x,y,z,feed,line,mx,my,mz";
  const auto joints = machine_->kinematics->joints();
  if (robot_) {
    h += ",qw,qx,qy,qz";
    for (std::size_t i = 0; i < joints.size(); ++i) h += fmt::format(",j{}", i + 1);
  } else {
    for (const kinematics::JointLimit& j : joints) h += ",motor_" + j.name;
  }
  if (spindle_columns_) h += ",spindle_rpm,spindle_actual_rpm,tool";
  *out_ << h << '\n';
}

void SetpointCsv::write(const planner::PathSetpoint& sp, const SpindleColumns& spindle) {
  row_.clear();
  auto out = std::back_inserter(row_);
  const kinematics::Kinematics& k = *machine_->kinematics;
  const kinematics::JointVector seed = q_;
  if (const kinematics::IkResult r = planner::setpoint_joints(sp, k, machine_->tool_orientation, seed, q_); !r)
    throw std::runtime_error(fmt::format("the machine cannot reach ({:.3f}, {:.3f}, {:.3f}) mm: {}", sp.machine.x(),
                                         sp.machine.y(), sp.machine.z(), kinematics::describe(r, k)));
  // A joint move (PTP) has no Cartesian point of its own: the pose is its joints' forward kinematics.
  const Eigen::Isometry3d pose = planner::setpoint_pose(sp, k, machine_->tool_orientation, q_);
  const Eigen::Vector3d machine = pose.translation(), program = machine - (sp.machine - sp.program);
  fmt::format_to(out, "{:.6f},{:.9f},{:.9f},{:.9f},{:.9f},{},{:.9f},{:.9f},{:.9f}", sp.t, program.x(), program.y(),
                 program.z(), sp.path.v, sp.line, machine.x(), machine.y(), machine.z());
  if (robot_) {
    const Eigen::Quaterniond o =
        sp.joint_move ? Eigen::Quaterniond(pose.linear()) : sp.orientation.value_or(machine_->tool_orientation);
    fmt::format_to(out, ",{:.9f},{:.9f},{:.9f},{:.9f}", o.w(), o.x(), o.y(), o.z());
  }
  const auto joints = k.joints();
  for (int i = 0; i < k.joint_count(); ++i)
    fmt::format_to(out, ",{:.9f}", kinematics::to_user_units(joints[static_cast<std::size_t>(i)], q_[i]));
  if (spindle_columns_) fmt::format_to(out, ",{:.3f},{:.3f},{}", spindle.spindle_rpm, spindle.spindle_actual_rpm, spindle.tool);
  row_ += '\n';
  out_->write(row_.data(), static_cast<std::streamsize>(row_.size()));
}

}  // namespace nurbsd::plan
