#pragma once
// Straight segment from start to end, u in [0, 1] (G0/G1 blocks).

#include "planner/geometry/Curve.hpp"

namespace nurbsd::planner {

class Line final : public Curve {
 public:
  // Throws std::invalid_argument for non-finite or coincident end points.
  Line(const Eigen::Vector3d& start, const Eigen::Vector3d& end);

  double u_begin() const override { return 0.0; }
  double u_end() const override { return 1.0; }
  CurveDerivatives derivatives(double u, int order = 3) const override;
  std::vector<double> breakpoints() const override { return {0.0, 1.0}; }

  const Eigen::Vector3d& start() const { return start_; }
  const Eigen::Vector3d& end() const { return end_; }
  double length() const { return (end_ - start_).norm(); }

 private:
  Eigen::Vector3d start_;
  Eigen::Vector3d end_;
};

}  // namespace nurbsd::planner
