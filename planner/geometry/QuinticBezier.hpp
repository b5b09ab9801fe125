#pragma once
// A degree-5 Bezier curve, u in [0, 1], held in the power basis and evaluated by Horner's rule: the corner
// blend's shape, evaluated a few hundred times while its deviation is measured, at a fraction of the cost
// of the general NURBS evaluation. as_nurbs() is the same curve for the planner's path.

#include <array>

#include "planner/geometry/Curve.hpp"
#include "planner/geometry/Nurbs.hpp"

namespace nurbsd::planner {

class QuinticBezier final : public Curve {
 public:
  explicit QuinticBezier(const std::array<Eigen::Vector3d, 6>& control_points);

  double u_begin() const override { return 0.0; }
  double u_end() const override { return 1.0; }
  CurveDerivatives derivatives(double u, int order = 3) const override;
  std::vector<double> breakpoints() const override { return {0.0, 1.0}; }

  const std::array<Eigen::Vector3d, 6>& control_points() const { return control_points_; }
  Nurbs as_nurbs() const;  // clamped knots 0 x6, 1 x6, unit weights

 private:
  std::array<Eigen::Vector3d, 6> control_points_;
  std::array<Eigen::Vector3d, 6> power_;  // B(u) = sum power_[k] u^k
};

}  // namespace nurbsd::planner
