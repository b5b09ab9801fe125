#pragma once
// FULL_POSE (KRL #VAR): R(s) = Rot(axis, theta * s) * R_start, one fixed axis, theta = the angle of
// R_target * R_start^-1 in [0, pi] (the shorter way round), so theta_i = theta * l / L.

#include "planner/orientation/RotationalInterpolation.hpp"

namespace nurbsd::planner {

class ScrewOrientation final : public RotationalInterpolation {
 public:
  ScrewOrientation(const Eigen::Quaterniond& start, const Eigen::Quaterniond& target, double path_length_mm);

  Eigen::Quaterniond orientation(double s, const CurveDerivatives& d) const override;
  double angular_rate(double, const CurveDerivatives&) const override { return rate_; }

  double angle() const { return angle_; }
  const Eigen::Vector3d& axis() const { return axis_; }

 private:
  Eigen::Quaterniond start_;
  Eigen::Vector3d axis_;
  double angle_;
  double rate_;
};

}  // namespace nurbsd::planner
