#include "planner/joints/SetpointJoints.hpp"

namespace nurbsd::planner {

kinematics::IkResult setpoint_joints(const PathSetpoint& sp, const kinematics::Kinematics& kinematics, const Eigen::Quaterniond& fixed,
                              const kinematics::JointVector& seed, kinematics::JointVector& q) {
  if (sp.joint_move) {
    sp.joint_move->at(sp.fraction, q);
    return {};
  }
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = sp.orientation.value_or(fixed).toRotationMatrix();
  pose.translation() = sp.machine;
  return kinematics.inverse(pose, seed, q);
}

Eigen::Isometry3d setpoint_pose(const PathSetpoint& sp, const kinematics::Kinematics& kinematics, const Eigen::Quaterniond& fixed,
                                const kinematics::JointVector& q) {
  if (sp.joint_move) return kinematics.forward(q);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = sp.orientation.value_or(fixed).toRotationMatrix();
  pose.translation() = sp.machine;
  return pose;
}

}  // namespace nurbsd::planner
