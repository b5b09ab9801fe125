#pragma once
// Z_POSE and Z_POSE_NO_SPIN: R(s) = Rot(n, alpha * s) * R_start * Rot(z, beta * s). The tilt turns the
// start Z onto the target Z about their common normal n (alpha = the angle between them); the spin
// turns about the tool's own Z by beta, the angle from the tilted X to the target X. Both go in
// proportion to path length; without the spin (beta = 0) X/Y end where the tilt leaves them.
// n stays perpendicular to the moving Z, so |omega| = sqrt(alpha^2 + beta^2) / L, constant.

#include "planner/orientation/RotationalInterpolation.hpp"

namespace nurbsd::planner {

class ZAxisOrientation final : public RotationalInterpolation {
 public:
  ZAxisOrientation(const Eigen::Quaterniond& start, const Eigen::Quaterniond& target, double path_length_mm,
                   bool spin);

  Eigen::Quaterniond orientation(double s, const CurveDerivatives& d) const override;
  double angular_rate(double, const CurveDerivatives&) const override { return rate_; }

  double tilt_angle() const { return tilt_; }
  double spin_angle() const { return spin_; }
  const Eigen::Vector3d& tilt_axis() const { return tilt_axis_; }

 private:
  Eigen::Quaterniond start_;
  Eigen::Vector3d tilt_axis_;
  double tilt_;
  double spin_;
  double rate_;
};

}  // namespace nurbsd::planner
