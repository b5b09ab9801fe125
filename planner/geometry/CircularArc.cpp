#include "planner/geometry/CircularArc.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace nurbsd::planner {

CircularArc::CircularArc(const Eigen::Vector3d& start, const Eigen::Vector3d& end, const Eigen::Vector3d& centre,
                         const Eigen::Vector3d& normal, ArcDirection direction, int full_turns,
                         double radius_tolerance) {
  if (!start.allFinite() || !end.allFinite() || !centre.allFinite() || !normal.allFinite())
    throw std::invalid_argument("CircularArc: start, end, centre and normal must be finite");
  if (normal.norm() == 0.0) throw std::invalid_argument("CircularArc: normal is the zero vector");
  if (full_turns < 0) throw std::invalid_argument("CircularArc: full_turns must be >= 0");
  if (!(radius_tolerance >= 0.0)) throw std::invalid_argument("CircularArc: radius_tolerance must be >= 0");
  normal_ = normal.normalized();
  centre_ = centre + normal_ * normal_.dot(start - centre);
  const Eigen::Vector3d to_start = start - centre_;
  radius_ = to_start.norm();
  if (radius_ == 0.0) throw std::invalid_argument("CircularArc: start point lies on the arc's axis");
  e1_ = to_start / radius_;
  e2_ = normal_.cross(e1_);
  rise_ = normal_.dot(end - start);
  const Eigen::Vector3d to_end = end - rise_ * normal_ - centre_;
  const double end_radius = to_end.norm();
  if (std::abs(end_radius - radius_) > radius_tolerance)
    throw std::invalid_argument("CircularArc: start radius " + std::to_string(radius_) + " and end radius " +
                                std::to_string(end_radius) + " differ by more than " +
                                std::to_string(radius_tolerance) + " mm");
  radius_change_ = end_radius - radius_;

  constexpr double two_pi = 2.0 * std::numbers::pi;
  const double angle = std::atan2(to_end.dot(e2_), to_end.dot(e1_));  // (-pi, pi], counter-clockwise
  // Only an end on the start is a full turn (LinuxCNC's posemath: within 1e-6): the radius tolerance
  // is a bound on a spiral and much wider, and an arc of a few degrees ended within it.
  constexpr double closing_mm = 1e-6;
  const bool closes = (to_end - to_start).norm() <= closing_mm;
  double sweep = 0.0;
  if (closes) {
    sweep = two_pi;
  } else if (direction == ArcDirection::counter_clockwise) {
    sweep = angle > 0.0 ? angle : angle + two_pi;
  } else {
    sweep = angle < 0.0 ? -angle : two_pi - angle;
  }
  sweep += two_pi * full_turns;
  sweep_ = direction == ArcDirection::counter_clockwise ? sweep : -sweep;
}

CurveDerivatives CircularArc::derivatives(double u, int order) const {
  u = std::clamp(u, 0.0, 1.0);
  const double phi = sweep_ * u;
  const double cos_phi = std::cos(phi);
  const double sin_phi = std::sin(phi);
  const Eigen::Vector3d radial = cos_phi * e1_ + sin_phi * e2_;  // d/dphi radial = along
  const Eigen::Vector3d along = -sin_phi * e1_ + cos_phi * e2_;  // d/dphi along = -radial
  const double r = radius_ + radius_change_ * u;
  const double dr = radius_change_;
  const double th = sweep_;
  CurveDerivatives d;
  d.point = centre_ + r * radial + (rise_ * u) * normal_;
  if (order >= 1) d.d1 = dr * radial + (r * th) * along + rise_ * normal_;
  if (order >= 2) d.d2 = (2.0 * dr * th) * along - (r * th * th) * radial;
  if (order >= 3) d.d3 = (-3.0 * dr * th * th) * radial - (r * th * th * th) * along;
  return d;
}

}  // namespace nurbsd::planner
