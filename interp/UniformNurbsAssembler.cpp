#include "interp/UniformNurbsAssembler.hpp"

#include <fmt/format.h>

#include "interp/ProgramError.hpp"

namespace nurbsd::interp {

void UniformNurbsAssembler::begin(int order, const Eigen::Vector3d& current, double weight,
                                  const SourceLocation& code) {
  curve_ = NurbsMove{};
  curve_.order = order;
  curve_.dialect = NurbsDialect::linuxcnc_g5_2;
  active_ = true;
  started_at_ = code;
  add_control_point(current, weight, code);
}

void UniformNurbsAssembler::add_control_point(const Eigen::Vector3d& point, double weight,
                                              const SourceLocation& weight_at) {
  if (!(weight > 0))
    throw ProgramError(weight_at, fmt::format("G5.2 weight P{} must be greater than 0", weight));
  curve_.control_points.push_back(point);
  curve_.weights.push_back(weight);
}

NurbsMove UniformNurbsAssembler::finish(const SourceLocation& end_at) {
  int order = curve_.order;
  int points = static_cast<int>(curve_.control_points.size());
  if (points < order)
    throw ProgramError(end_at, fmt::format("a G5.2 spline of order L{} needs at least {} control "
                                           "points (the current position counts as the first); "
                                           "it has {}",
                                           order, order, points));
  // Clamped and uniform: `order` zeros, 1 .. points-order, then `order` times points-order+1.
  curve_.knots.resize(static_cast<std::size_t>(points + order));
  for (int i = 0; i < points + order; ++i)
    curve_.knots[static_cast<std::size_t>(i)] =
        i < order ? 0.0 : (i < points ? i - order + 1.0 : points - order + 1.0);
  active_ = false;
  return std::move(curve_);
}

}  // namespace nurbsd::interp
