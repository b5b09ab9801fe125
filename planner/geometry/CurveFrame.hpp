#pragma once
// Curvature (paper eq. 32) and the Frenet frame (eqs. 29-30) of a curve at one parameter, from its
// first and second derivatives: T = C'/|C'|, B = C' x C'' / |C' x C''|, N = B x T, k = |C' x C''| / |C'|^3.

#include <Eigen/Core>

#include "planner/geometry/Curve.hpp"

namespace nurbsd::planner {

double curvature(const CurveDerivatives& d);

struct CurveFrame {
  Eigen::Vector3d tangent;
  Eigen::Vector3d normal;    // towards the centre of curvature
  Eigen::Vector3d binormal;
  double curvature = 0.0;    // 1/mm

  // Where the curve is straight (k = 0) normal is some unit vector perpendicular to the tangent, so the
  // frame stays orthonormal. Undefined where C'(u) = 0.
  static CurveFrame at(const CurveDerivatives& d);
};

}  // namespace nurbsd::planner
