#include "planner/orientation/PathRelativeOrientation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace nurbsd::planner {

PathRelativeOrientation::PathRelativeOrientation(std::unique_ptr<const RotationalInterpolation> inner,
                                                 const Eigen::Vector3d& axis, double angle, double length_mm)
    : inner_(std::move(inner)), axis_(axis.normalized()), angle_(angle), rate_(std::abs(angle) / length_mm) {
  if (!inner_) throw std::invalid_argument("path-relative orientation without an inner interpolation");
  if (!(length_mm > 0.0)) throw std::invalid_argument("path-relative orientation over a path of no length");
}

Eigen::Quaterniond PathRelativeOrientation::orientation(double s, const CurveDerivatives& d) const {
  const double f = std::clamp(s, 0.0, 1.0);
  return (Eigen::Quaterniond(Eigen::AngleAxisd(angle_ * f, axis_)) * inner_->orientation(f, d)).normalized();
}

double PathRelativeOrientation::angular_rate(double s, const CurveDerivatives& d) const {
  return rate_ + inner_->angular_rate(s, d);
}

CircleTurn circle_turn(const Curve& circle, double length_mm) {
  const CurveDerivatives d = circle.derivatives(circle.u_begin(), 2);
  const Eigen::Vector3d b = d.d1.cross(d.d2);
  const double speed = d.d1.norm();
  if (!(b.norm() > 0.0) || !(speed > 0.0)) throw std::invalid_argument("path-relative orientation on a curve that does not turn");
  return {b.normalized(), length_mm * b.norm() / (speed * speed * speed)};
}

std::unique_ptr<RotationalInterpolation> make_path_relative_orientation(RotationalInterpolationInput in,
                                                                        const Curve& circle) {
  const CircleTurn turn = circle_turn(circle, in.path_length_mm);
  in.target = (Eigen::Quaterniond(Eigen::AngleAxisd(-turn.angle, turn.axis)) * in.target).normalized();
  return std::make_unique<PathRelativeOrientation>(make_rotational_interpolation(in, circle), turn.axis, turn.angle,
                                                   in.path_length_mm);
}

}  // namespace nurbsd::planner
