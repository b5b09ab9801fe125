#pragma once
// What every 6R solver shares: forward kinematics, Jacobian and limits come from the chain; the
// subclasses differ only in how they invert it.
#include <vector>

#include "kinematics/Kinematics.hpp"
#include "kinematics/SerialChain.hpp"

namespace nurbsd::kinematics {

class SerialRobot : public Kinematics {
 public:
  explicit SerialRobot(SerialChain chain) : chain_(std::move(chain)) {
    for (const ChainJoint& j : chain_.joints()) limits_.push_back(j.limit);
  }

  const SerialChain& chain() const { return chain_; }
  std::span<const JointLimit> joints() const override { return limits_; }
  int cartesian_dof() const override { return 6; }
  Eigen::Isometry3d forward(const JointVector& q) const override { return chain_.forward(q); }
  void jacobian(const JointVector& q, Jacobian& j) const override { chain_.jacobian(q, j); }

 protected:
  SerialChain chain_;
  std::vector<JointLimit> limits_;
};

}  // namespace nurbsd::kinematics
