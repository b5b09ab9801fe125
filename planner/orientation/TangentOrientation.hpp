#pragma once
// X_TANGENT_POSE: the tool X axis is the path tangent T; Z is the reference (a surface normal, or the
// curve's binormal) made perpendicular to T; the roll about X away from that frame goes from the
// start's to the target's in proportion to path length:
//   R(s) = [T, Z_ref x T, Z_ref] * Rot(x, phi_0 + (phi_1 - phi_0) * s).
// The start and target give only their roll (their Z seen about the end tangents); a start whose X
// is off the tangent is turned onto it at s = 0, so the motion before should end along it.
// |omega| = |omega_frame + (phi_1 - phi_0) / L * T|, with omega_frame = 1/2 sum e_i x de_i/dl from
// the curve's derivatives (closed form, no differencing).

#include "planner/orientation/RotationalInterpolation.hpp"

namespace nurbsd::planner {

class TangentOrientation final : public RotationalInterpolation {
 public:
  // begin/end: the curve's derivatives at its two ends (order 2, or 3 for a binormal reference).
  TangentOrientation(const Eigen::Quaterniond& start, const Eigen::Quaterniond& target, double path_length_mm,
                     const TangentReference& reference, const CurveDerivatives& begin, const CurveDerivatives& end);

  Eigen::Quaterniond orientation(double s, const CurveDerivatives& d) const override;
  double angular_rate(double s, const CurveDerivatives& d) const override;

  double start_roll() const { return roll_start_; }
  double roll_change() const { return roll_change_; }

 private:
  Eigen::Matrix3d frame(const CurveDerivatives& d) const;  // [T, Z_ref x T, Z_ref]
  double roll_of(const Eigen::Quaterniond& q, const CurveDerivatives& d) const;

  TangentReference reference_;
  double path_length_;
  double roll_start_;
  double roll_change_;
};

}  // namespace nurbsd::planner
