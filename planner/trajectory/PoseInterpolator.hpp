#pragma once
// One robot motion cycle by cycle: the tool point from a BlockInterpolator (curve, arc length,
// profile) and the tool orientation from a RotationalInterpolation at the same path fraction, as a
// pose for the kinematics. Bounded work and no allocation per cycle.

#include <Eigen/Geometry>

#include "planner/trajectory/BlockInterpolator.hpp"
#include "planner/orientation/RotationalInterpolation.hpp"

namespace nurbsd::planner {

struct PoseSetpoint {
  Setpoint path;                     // point, tangent, s, v, a, u
  Eigen::Quaterniond orientation;    // tool orientation
  double angular_speed_rad_s = 0.0;  // angular_rate * v: what an orientation speed limit bounds
  Eigen::Isometry3d pose() const {
    Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
    p.linear() = orientation.toRotationMatrix();
    p.translation() = path.point;
    return p;
  }
};

class PoseInterpolator {
 public:
  // Keeps references; `position` runs over table's curve, the one `orientation` was made for.
  PoseInterpolator(BlockInterpolator& position, const ArcLengthTable& table, const RotationalInterpolation& orientation);

  PoseSetpoint next();
  bool done() const { return position_->done(); }

 private:
  BlockInterpolator* position_;
  const RotationalInterpolation* orientation_;
  const ArcLengthTable* table_;
};

}  // namespace nurbsd::planner
