#include "planner/trajectory/PoseInterpolator.hpp"

namespace nurbsd::planner {

PoseInterpolator::PoseInterpolator(BlockInterpolator& position, const ArcLengthTable& table,
                                   const RotationalInterpolation& orientation)
    : position_(&position), orientation_(&orientation), table_(&table) {}

PoseSetpoint PoseInterpolator::next() {
  PoseSetpoint out;
  out.path = position_->next();
  const double s = out.path.path.s / table_->length();
  const CurveDerivatives d = table_->curve().derivatives(out.path.u);
  out.orientation = orientation_->orientation(s, d);
  out.angular_speed_rad_s = orientation_->angular_rate(s, d) * out.path.path.v;
  return out;
}

}  // namespace nurbsd::planner
