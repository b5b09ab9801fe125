#include "kinematics/GantryXyz.hpp"

#include <stdexcept>
#include <string>

namespace nurbsd::kinematics {

GantryXyz::GantryXyz(std::vector<JointLimit> joints, std::vector<GantryMotor> motors)
    : joints_(std::move(joints)), motors_(std::move(motors)) {
  if (joints_.size() != motors_.size()) throw std::invalid_argument("gantry: one motor description per joint");
  if (joints_.size() > static_cast<size_t>(kMaxJoints))
    throw std::invalid_argument("gantry: at most " + std::to_string(kMaxJoints) + " motors");
  for (const GantryMotor& m : motors_) {
    if (m.axis < 0 || m.axis > 2) throw std::invalid_argument("gantry: motor axis must be X, Y or Z");
    if (m.sign != 1.0 && m.sign != -1.0) throw std::invalid_argument("gantry: motor sign must be +1 or -1");
    ++motors_on_axis_[m.axis];
  }
  static const char* const names[3] = {"X", "Y", "Z"};
  for (int a = 0; a < 3; ++a)
    if (motors_on_axis_[a] < 1 || motors_on_axis_[a] > 2)
      throw std::invalid_argument(std::string("gantry: axis ") + names[a] + " needs one or two motors, has " +
                                  std::to_string(motors_on_axis_[a]));
}

Eigen::Isometry3d GantryXyz::forward(const JointVector& q) const {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < motors_.size(); ++i) {
    const GantryMotor& m = motors_[i];
    p[m.axis] += (m.sign * q[i] + m.offset) / motors_on_axis_[m.axis];
  }
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = p;
  return pose;
}

IkResult GantryXyz::inverse(const Eigen::Isometry3d& pose, const JointVector& /*seed*/, JointVector& q) const {
  q.resize(joint_count());
  for (size_t i = 0; i < motors_.size(); ++i) {
    const GantryMotor& m = motors_[i];
    q[i] = m.sign * (pose.translation()[m.axis] - m.offset);
    if (!joints_[i].contains(q[i])) return {IkStatus::joint_limit, static_cast<int>(i), q[i]};
  }
  return {};
}

void GantryXyz::jacobian(const JointVector& /*q*/, Jacobian& j) const {
  j.setZero(6, joint_count());
  for (size_t i = 0; i < motors_.size(); ++i) {
    const GantryMotor& m = motors_[i];
    j(m.axis, static_cast<Eigen::Index>(i)) = m.sign / motors_on_axis_[m.axis];
  }
}

}  // namespace nurbsd::kinematics
