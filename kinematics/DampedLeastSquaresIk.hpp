#pragma once
// Numerical inverse kinematics for any serial chain: damped least squares (Levenberg-Marquardt
// with the damping tied to the error, after Yamashita and Fukushima), started at the seed so it
// follows the seed's branch. Bounded iterations; a pose it cannot reach in them is an error.
#include "kinematics/SerialRobot.hpp"

namespace nurbsd::kinematics {

struct DampedLeastSquaresOptions {
  int max_iterations = 100;
  double position_tolerance = 1e-7;     // mm
  double orientation_tolerance = 1e-10;  // rad
  double max_step = 0.3;                 // rad per iteration, keeps far seeds on their branch
  double length_scale = 1000.0;          // mm that weigh like 1 rad in the error norm
};

class DampedLeastSquaresIk final : public SerialRobot {
 public:
  explicit DampedLeastSquaresIk(SerialChain chain, DampedLeastSquaresOptions options = {});

  const DampedLeastSquaresOptions& options() const { return options_; }
  IkResult inverse(const Eigen::Isometry3d& pose, const JointVector& seed, JointVector& q) const override;

 private:
  DampedLeastSquaresOptions options_;
};

}  // namespace nurbsd::kinematics
