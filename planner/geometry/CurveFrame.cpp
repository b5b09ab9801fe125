#include "planner/geometry/CurveFrame.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace nurbsd::planner {

double curvature(const CurveDerivatives& d) {
  const double speed = d.d1.norm();
  return d.d1.cross(d.d2).norm() / (speed * speed * speed);
}

CurveFrame CurveFrame::at(const CurveDerivatives& d) {
  CurveFrame f;
  f.tangent = d.d1.normalized();
  const Eigen::Vector3d b = d.d1.cross(d.d2);
  const double b_norm = b.norm();
  const double speed = d.d1.norm();
  f.curvature = b_norm / (speed * speed * speed);
  // Relative test: a cross product this small is rounding noise of parallel C' and C''.
  if (b_norm > 1e-14 * speed * d.d2.norm() && b_norm > 0.0) {
    f.binormal = b / b_norm;
    f.normal = f.binormal.cross(f.tangent);
  } else {
    f.curvature = 0.0;
    f.normal = f.tangent.unitOrthogonal();
    f.binormal = f.tangent.cross(f.normal);
  }
  return f;
}

}  // namespace nurbsd::planner
