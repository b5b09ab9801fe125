#pragma once
// Non-uniform rational B-spline of degree 1..5 on a clamped knot vector (G06.2 blocks, the paper's curves).
// Evaluated with the B-spline basis and its derivatives in homogeneous coordinates (wx, wy, wz, w);
// derivatives of the rational curve follow from the quotient rule.

#include <Eigen/Core>
#include <vector>

#include "planner/geometry/Curve.hpp"

namespace nurbsd::planner {

class Nurbs final : public Curve {
 public:
  static constexpr int max_degree = 5;

  // weights empty: all 1 (a non-rational B-spline). Throws std::invalid_argument naming the first
  // violated rule: degree in 1..5, at least degree+1 points, knot count = points + degree + 1, knots
  // non-decreasing and clamped (first and last degree+1 equal), interior multiplicity <= degree,
  // weights > 0, every value finite.
  Nurbs(int degree, std::vector<Eigen::Vector3d> points, std::vector<double> weights, std::vector<double> knots);

  double u_begin() const override { return knots_[degree_]; }
  double u_end() const override { return knots_[knots_.size() - 1 - degree_]; }
  CurveDerivatives derivatives(double u, int order = 3) const override;
  std::vector<double> breakpoints() const override;  // the distinct knots

  int degree() const { return degree_; }
  const std::vector<Eigen::Vector3d>& points() const { return points_; }
  const std::vector<double>& weights() const { return weights_; }
  const std::vector<double>& knots() const { return knots_; }

 private:
  int span_of(double u) const;

  int degree_;
  std::vector<Eigen::Vector3d> points_;
  std::vector<double> weights_;
  std::vector<double> knots_;
  std::vector<Eigen::Vector4d> homogeneous_;  // (w*P, w)
};

}  // namespace nurbsd::planner
