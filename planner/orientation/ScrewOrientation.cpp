#include "planner/orientation/ScrewOrientation.hpp"

#include <algorithm>

namespace nurbsd::planner {

ScrewOrientation::ScrewOrientation(const Eigen::Quaterniond& start, const Eigen::Quaterniond& target,
                                   double path_length_mm)
    : start_(start.normalized()) {
  // Eigen's AngleAxis from a quaternion takes |w|, so the angle is already in [0, pi].
  const Eigen::AngleAxisd turn(target.normalized() * start_.conjugate());
  axis_ = turn.axis();
  angle_ = turn.angle();
  rate_ = angle_ == 0.0 ? 0.0 : angle_ / path_length_mm;
}

Eigen::Quaterniond ScrewOrientation::orientation(double s, const CurveDerivatives&) const {
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle_ * std::clamp(s, 0.0, 1.0), axis_)) * start_;
}

}  // namespace nurbsd::planner
