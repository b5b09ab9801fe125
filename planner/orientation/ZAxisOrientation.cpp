#include "planner/orientation/ZAxisOrientation.hpp"

#include <algorithm>
#include <cmath>

namespace nurbsd::planner {

ZAxisOrientation::ZAxisOrientation(const Eigen::Quaterniond& start, const Eigen::Quaterniond& target,
                                   double path_length_mm, bool spin)
    : start_(start.normalized()) {
  const Eigen::Quaterniond goal = target.normalized();
  const Eigen::Vector3d z0 = start_ * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d z1 = goal * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d n = z0.cross(z1);
  tilt_ = std::atan2(n.norm(), z0.dot(z1));
  // Parallel Z axes leave the normal free: any axis perpendicular to Z0 tilts by 0 or pi.
  tilt_axis_ = n.norm() > 1e-12 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d(start_ * Eigen::Vector3d::UnitX());
  const Eigen::Quaterniond tilted = Eigen::Quaterniond(Eigen::AngleAxisd(tilt_, tilt_axis_)) * start_;
  const Eigen::Vector3d x_tilted = tilted * Eigen::Vector3d::UnitX();
  const Eigen::Vector3d x1 = goal * Eigen::Vector3d::UnitX();
  const Eigen::Vector3d z_tilted = tilted * Eigen::Vector3d::UnitZ();
  spin_ = spin ? std::atan2(x_tilted.cross(x1).dot(z_tilted), x_tilted.dot(x1)) : 0.0;
  const double total = std::hypot(tilt_, spin_);
  rate_ = total == 0.0 ? 0.0 : total / path_length_mm;
}

Eigen::Quaterniond ZAxisOrientation::orientation(double s, const CurveDerivatives&) const {
  const double f = std::clamp(s, 0.0, 1.0);
  return Eigen::Quaterniond(Eigen::AngleAxisd(tilt_ * f, tilt_axis_)) * start_ *
         Eigen::Quaterniond(Eigen::AngleAxisd(spin_ * f, Eigen::Vector3d::UnitZ()));
}

}  // namespace nurbsd::planner
