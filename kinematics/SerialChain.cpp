#include "kinematics/SerialChain.hpp"

#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace nurbsd::kinematics {
namespace {

constexpr double kMmPerM = 1000.0;

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  t.translation() = kMmPerM * Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return t;
}

}  // namespace

SerialChain::SerialChain(std::vector<ChainJoint> joints, const Eigen::Isometry3d& tip)
    : joints_(std::move(joints)), tip_(tip) {
  if (joints_.size() > static_cast<size_t>(kMaxJoints))
    throw std::invalid_argument("serial chain: at most " + std::to_string(kMaxJoints) + " joints");
}

SerialChain SerialChain::from_urdf_file(const std::filesystem::path& urdf, const std::string& base_link,
                                        const std::string& tool_link) {
  std::ifstream in(urdf);
  if (!in) throw std::runtime_error(urdf.string() + ": cannot open the URDF file");
  std::stringstream text;
  text << in.rdbuf();
  return from_urdf_string(text.str(), base_link, tool_link, urdf.string());
}

SerialChain SerialChain::from_urdf_string(const std::string& xml, const std::string& base_link,
                                          const std::string& tool_link, const std::string& source_name) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  if (!model) throw std::runtime_error(source_name + ": not a valid URDF document");
  if (!model->getLink(base_link))
    throw std::runtime_error(source_name + ": no link named '" + base_link + "' (base_link)");
  if (!model->getLink(tool_link))
    throw std::runtime_error(source_name + ": no link named '" + tool_link + "' (tool_link)");

  // Walk up from the tool to the base, then replay downwards.
  std::vector<urdf::JointConstSharedPtr> path;
  for (urdf::LinkConstSharedPtr link = model->getLink(tool_link); link->name != base_link;) {
    const urdf::JointConstSharedPtr parent_joint = link->parent_joint;
    if (!parent_joint)
      throw std::runtime_error(source_name + ": link '" + tool_link + "' is not below link '" + base_link + "'");
    path.push_back(parent_joint);
    link = model->getLink(parent_joint->parent_link_name);
  }
  std::reverse(path.begin(), path.end());

  std::vector<ChainJoint> joints;
  Eigen::Isometry3d pending = Eigen::Isometry3d::Identity();
  for (const urdf::JointConstSharedPtr& uj : path) {
    pending = pending * to_isometry(uj->parent_to_joint_origin_transform);
    if (uj->type == urdf::Joint::FIXED) continue;
    if (uj->type != urdf::Joint::REVOLUTE && uj->type != urdf::Joint::CONTINUOUS)
      throw std::runtime_error(source_name + ": joint '" + uj->name +
                               "' is not revolute (a serial robot chain takes revolute and fixed joints)");
    ChainJoint j;
    j.origin = pending;
    pending.setIdentity();
    j.axis = Eigen::Vector3d(uj->axis.x, uj->axis.y, uj->axis.z);
    if (j.axis.norm() < 1e-12) throw std::runtime_error(source_name + ": joint '" + uj->name + "' has a zero axis");
    j.axis.normalize();
    j.limit.name = uj->name;
    j.limit.type = JointType::revolute;
    if (uj->type == urdf::Joint::REVOLUTE) {  // urdfdom has made sure it has a <limit>
      j.limit.min = uj->limits->lower;
      j.limit.max = uj->limits->upper;
      if (!(j.limit.min < j.limit.max))
        throw std::runtime_error(source_name + ": joint '" + uj->name + "' has lower limit >= upper limit");
    }
    if (uj->limits && uj->limits->velocity > 0.0) j.limit.max_velocity = uj->limits->velocity;
    joints.push_back(std::move(j));
  }
  if (joints.empty())
    throw std::runtime_error(source_name + ": no movable joint between '" + base_link + "' and '" + tool_link + "'");
  if (joints.size() > static_cast<size_t>(kMaxJoints))
    throw std::runtime_error(source_name + ": chain has more than " + std::to_string(kMaxJoints) + " joints");
  return SerialChain(std::move(joints), pending);
}

Eigen::Isometry3d SerialChain::forward(const JointVector& q) const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (size_t i = 0; i < joints_.size(); ++i) {
    t = t * joints_[i].origin;
    t.rotate(Eigen::AngleAxisd(q[static_cast<Eigen::Index>(i)], joints_[i].axis));
  }
  return t * tip_;
}

void SerialChain::jacobian(const JointVector& q, Jacobian& j) const {
  const int n = size();
  j.resize(6, n);
  // Joint axes and points in the base frame, then each column about the tool point.
  Eigen::Vector3d axis[kMaxJoints];
  Eigen::Vector3d point[kMaxJoints];
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int i = 0; i < n; ++i) {
    t = t * joints_[i].origin;
    axis[i] = t.linear() * joints_[i].axis;
    point[i] = t.translation();
    t.rotate(Eigen::AngleAxisd(q[i], joints_[i].axis));
  }
  const Eigen::Vector3d tool = (t * tip_).translation();
  for (int i = 0; i < n; ++i) {
    j.block<3, 1>(0, i) = axis[i].cross(tool - point[i]);
    j.block<3, 1>(3, i) = axis[i];
  }
}

}  // namespace nurbsd::kinematics
