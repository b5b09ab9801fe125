#pragma once
// Circular arc in any plane (G2/G3 in G17/G18/G19 or any other), helical when the end point leaves the
// start point's plane, with full extra turns. u in [0, 1] sweeps the angle uniformly; the axial rise and
// (within radius_tolerance) a start/end radius difference are spread linearly over the sweep, so the arc
// ends exactly at the programmed end point.

#include "planner/geometry/ArcDirection.hpp"
#include "planner/geometry/Curve.hpp"

namespace nurbsd::planner {

class CircularArc final : public Curve {
 public:
  // centre may lie anywhere on the arc's axis (it is projected into the start point's plane).
  // full_turns: whole turns added to the sweep (G-code P minus 1). start == end (in the plane, within
  // 1e-6 mm) is a full turn.
  // Throws std::invalid_argument for a zero normal, a start on the axis, non-finite values, negative
  // full_turns or start/end radii differing by more than radius_tolerance (mm).
  CircularArc(const Eigen::Vector3d& start, const Eigen::Vector3d& end, const Eigen::Vector3d& centre,
              const Eigen::Vector3d& normal, ArcDirection direction, int full_turns = 0,
              double radius_tolerance = 1e-6);

  double u_begin() const override { return 0.0; }
  double u_end() const override { return 1.0; }
  CurveDerivatives derivatives(double u, int order = 3) const override;
  std::vector<double> breakpoints() const override { return {0.0, 1.0}; }

  const Eigen::Vector3d& centre() const { return centre_; }  // in the start point's plane
  const Eigen::Vector3d& normal() const { return normal_; }  // unit
  double radius() const { return radius_; }                  // at the start
  double end_radius() const { return radius_ + radius_change_; }
  double sweep() const { return sweep_; }  // signed angle about normal(), rad
  double rise() const { return rise_; }    // along normal(), mm

 private:
  Eigen::Vector3d centre_;
  Eigen::Vector3d normal_;
  Eigen::Vector3d e1_;  // from centre to start
  Eigen::Vector3d e2_;  // normal x e1
  double radius_ = 0.0;
  double radius_change_ = 0.0;
  double sweep_ = 0.0;
  double rise_ = 0.0;
};

}  // namespace nurbsd::planner
