#pragma once
// Closed-form inverse kinematics for 6R robots with an ortho-parallel base and a spherical wrist
// (Brandstötter, Angerer, Hofbaur 2014): four arm branches (shoulder front/back, elbow up/down)
// times two wrist branches. The branch returned is the one nearest the seed, angles unwrapped to
// it; at the wrist singularity (J5 = 0) J4 keeps the seed and J6 takes the rest of the rotation.
#include <array>

#include "kinematics/OpwGeometry.hpp"
#include "kinematics/SerialRobot.hpp"

namespace nurbsd::kinematics {

struct OpwSolutions {
  // Branch index: 4 * shoulder + 2 * elbow + wrist. Angles are any 2*pi representative (inverse()
  // unwraps them to the seed).
  std::array<std::array<double, 6>, 8> q{};
  std::array<bool, 8> valid{};
};

class OpwKinematics final : public SerialRobot {
 public:
  // |sin J5| below this: J4 and J6 turn about one line and only their sum is determined.
  static constexpr double kWristSingular = 1e-10;

  // Throws std::invalid_argument naming the joint when the chain is not of the OPW form.
  explicit OpwKinematics(SerialChain chain);

  const OpwGeometry& geometry() const { return geometry_; }

  // Every branch reaching `pose` (joint limits not applied); `seed` (6 values) fills in what
  // singular configurations leave free: J4 at the wrist singularity, J1 with the wrist centre on
  // J1's axis.
  void solve_all(const Eigen::Isometry3d& pose, const JointVector& seed, OpwSolutions& out) const;

  IkResult inverse(const Eigen::Isometry3d& pose, const JointVector& seed, JointVector& q) const override;

 private:
  OpwGeometry geometry_;
};

}  // namespace nurbsd::kinematics
