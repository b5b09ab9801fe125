#pragma once
// A parametric path C(u), u in [u_begin, u_end]: the one face Line, CircularArc and Nurbs show to the
// arc-length table, the predictor-corrector and the interpolator.

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products: every user of a curve needs them
#include <vector>

namespace nurbsd::planner {

// C(u) and its derivatives with respect to u; entries above the requested order are zero.
struct CurveDerivatives {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d d1 = Eigen::Vector3d::Zero();
  Eigen::Vector3d d2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d d3 = Eigen::Vector3d::Zero();
};

class Curve {
 public:
  virtual ~Curve() = default;
  virtual double u_begin() const = 0;
  virtual double u_end() const = 0;
  // order in 0..3. u outside the range is taken at the nearer end. Allocates nothing (real-time path).
  virtual CurveDerivatives derivatives(double u, int order = 3) const = 0;
  // Sorted parameters from u_begin to u_end (both included) between which the curve is smooth
  // (C-infinity): quadrature and extrapolation never straddle one of these.
  virtual std::vector<double> breakpoints() const = 0;

  Eigen::Vector3d point(double u) const { return derivatives(u, 0).point; }
};

}  // namespace nurbsd::planner
