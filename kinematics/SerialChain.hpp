#pragma once
// A chain of revolute joints read from a URDF (urdfdom): walked from the base link to the tool
// link, fixed joints folded into the next joint's origin (or into the tip). Lengths in mm.
// Forward kinematics and the Jacobian for any such chain; the solvers build on it.
#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <vector>

#include "kinematics/JointSpace.hpp"

namespace nurbsd::kinematics {

struct ChainJoint {
  Eigen::Isometry3d origin;  // joint frame in the previous joint's frame (mm), fixed joints folded in
  Eigen::Vector3d axis;      // unit rotation axis in the joint frame
  JointLimit limit;          // position and velocity from the URDF; max_accel is not in URDF (infinite)
};

class SerialChain {
 public:
  SerialChain() = default;
  SerialChain(std::vector<ChainJoint> joints, const Eigen::Isometry3d& tip);

  // Throws std::runtime_error naming the file, the links or the joint that does not fit.
  static SerialChain from_urdf_file(const std::filesystem::path& urdf, const std::string& base_link,
                                    const std::string& tool_link);
  static SerialChain from_urdf_string(const std::string& xml, const std::string& base_link,
                                      const std::string& tool_link, const std::string& source_name);

  int size() const { return static_cast<int>(joints_.size()); }
  const std::vector<ChainJoint>& joints() const { return joints_; }
  // Limits from elsewhere (the machine file adds acceleration and may tighten the URDF's).
  void set_limit(int joint, const JointLimit& limit) { joints_.at(static_cast<size_t>(joint)).limit = limit; }
  const Eigen::Isometry3d& tip() const { return tip_; }
  // Appends a tool (TCP) transform, in the current tip frame.
  void append_tool(const Eigen::Isometry3d& tool) { tip_ = tip_ * tool; }

  Eigen::Isometry3d forward(const JointVector& q) const;
  void jacobian(const JointVector& q, Jacobian& j) const;

 private:
  std::vector<ChainJoint> joints_;
  Eigen::Isometry3d tip_ = Eigen::Isometry3d::Identity();  // tool frame in the last joint's frame
};

}  // namespace nurbsd::kinematics
