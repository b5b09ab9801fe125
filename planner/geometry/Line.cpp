#include "planner/geometry/Line.hpp"

#include <algorithm>
#include <stdexcept>

namespace nurbsd::planner {

Line::Line(const Eigen::Vector3d& start, const Eigen::Vector3d& end) : start_(start), end_(end) {
  if (!start.allFinite() || !end.allFinite()) throw std::invalid_argument("Line: end points must be finite");
  if ((end - start).norm() == 0.0) throw std::invalid_argument("Line: start and end points coincide");
}

CurveDerivatives Line::derivatives(double u, int order) const {
  u = std::clamp(u, 0.0, 1.0);
  CurveDerivatives d;
  d.point = start_ + u * (end_ - start_);
  if (order >= 1) d.d1 = end_ - start_;
  return d;
}

}  // namespace nurbsd::planner
