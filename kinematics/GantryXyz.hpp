#pragma once
// Cartesian gantry: every motor drives one of X, Y, Z, with a sign and an offset. An axis may
// have two motors (a dual-drive Y): the inverse commands both to the same place, the forward reads
// their mean, so the pair stays in step.
#include <vector>

#include "kinematics/Kinematics.hpp"

namespace nurbsd::kinematics {

struct GantryMotor {
  int axis = 0;          // 0 = X, 1 = Y, 2 = Z
  double sign = 1.0;     // +1 or -1
  double offset = 0.0;   // mm: machine coordinate = sign * motor + offset
};

class GantryXyz final : public Kinematics {
 public:
  // One limit and one motor description per joint, in the same order. Throws std::invalid_argument
  // when an axis has no motor or more than two.
  GantryXyz(std::vector<JointLimit> joints, std::vector<GantryMotor> motors);

  std::span<const JointLimit> joints() const override { return joints_; }
  int cartesian_dof() const override { return 3; }
  const std::vector<GantryMotor>& motors() const { return motors_; }

  Eigen::Isometry3d forward(const JointVector& q) const override;
  // Orientation is ignored (a gantry holds it fixed); the seed is not needed.
  IkResult inverse(const Eigen::Isometry3d& pose, const JointVector& seed, JointVector& q) const override;
  void jacobian(const JointVector& q, Jacobian& j) const override;

 private:
  std::vector<JointLimit> joints_;
  std::vector<GantryMotor> motors_;
  int motors_on_axis_[3] = {0, 0, 0};
};

}  // namespace nurbsd::kinematics
