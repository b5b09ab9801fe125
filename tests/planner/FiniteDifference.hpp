#pragma once
// Central differences of a curve's own lower derivatives: a second method for its analytic derivatives.

#include "planner/geometry/Curve.hpp"

namespace nurbsd::planner::test {

// Derivative of order k (1..3) at u from order k-1 evaluations at u +- h.
inline Eigen::Vector3d central_difference(const Curve& c, double u, int k, double h) {
  auto pick = [k](const CurveDerivatives& d) { return k == 1 ? d.point : k == 2 ? d.d1 : d.d2; };
  return (pick(c.derivatives(u + h, k - 1)) - pick(c.derivatives(u - h, k - 1))) / (2.0 * h);
}

}  // namespace nurbsd::planner::test
