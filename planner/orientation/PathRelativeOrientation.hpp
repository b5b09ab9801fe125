#pragma once
// An orientation taken relative to a frame that turns with the path about a fixed axis (KRL
// $CIRC_TYPE #PATH on a circle): R(s) = Rot(axis, angle s) * inner(s). The inner interpolation runs
// from the start orientation to the target turned back by the whole angle, so R(1) is the target and,
// with a fixed inner orientation, the tool keeps its attitude to the circle's tangent.
// angular_rate is the bound |angle| / L + inner rate (|w1 + w2| <= |w1| + |w2|): a speed limit from it
// is kept, at the cost of some speed when the two turns partly cancel.

#include <memory>

#include "planner/orientation/RotationalInterpolation.hpp"

namespace nurbsd::planner {

class PathRelativeOrientation final : public RotationalInterpolation {
 public:
  // axis: unit vector; angle: rad turned over the path of length_mm (> 0).
  PathRelativeOrientation(std::unique_ptr<const RotationalInterpolation> inner, const Eigen::Vector3d& axis,
                          double angle, double length_mm);

  Eigen::Quaterniond orientation(double s, const CurveDerivatives& d) const override;
  double angular_rate(double s, const CurveDerivatives& d) const override;

 private:
  std::unique_ptr<const RotationalInterpolation> inner_;
  Eigen::Vector3d axis_;
  double angle_;
  double rate_;  // |angle| / length, rad/mm
};

// A circle's axis and turning angle (about that axis) from its curvature: rad = length * |d1 x d2| / |d1|^3.
struct CircleTurn {
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double angle = 0.0;
};
CircleTurn circle_turn(const Curve& circle, double length_mm);

// Makes `in` relative to the circle's turning frame: the inner interpolation from in.start to the
// target turned back by the circle's angle. Throws like make_rotational_interpolation.
std::unique_ptr<RotationalInterpolation> make_path_relative_orientation(RotationalInterpolationInput in,
                                                                        const Curve& circle);

}  // namespace nurbsd::planner
