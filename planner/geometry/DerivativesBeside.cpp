#include "planner/geometry/DerivativesBeside.hpp"

#include <cmath>

namespace nurbsd::planner {

double parameter_beside(const Curve& curve, double u, double toward, double hair) {
  const double way = toward - u;
  double at = u + std::copysign(hair, way);
  if (!(way != 0.0)) return at;
  const double chord_speed = (curve.point(toward) - curve.point(u)).norm() / std::abs(way);
  for (double f = 1e-6; !(curve.derivatives(at, 1).d1.norm() >= 1e-2 * chord_speed) && f <= 0.1 * (1 + 1e-9); f *= 10.0)
    at = u + f * way;
  return at;
}

}  // namespace nurbsd::planner
