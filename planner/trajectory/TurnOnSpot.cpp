#include "planner/trajectory/TurnOnSpot.hpp"

#include <cmath>
#include <stdexcept>

#include "planner/geometry/Line.hpp"
#include "planner/orientation/ScrewOrientation.hpp"

namespace nurbsd::planner {

double turn_on_spot_length(double angle_rad, double max_accel_rad_s2, const MotionLimits& path) {
  if (!(max_accel_rad_s2 > 0.0) || !std::isfinite(max_accel_rad_s2))
    throw std::invalid_argument(
        "a turn on the spot needs an orientation acceleration limit ([path] max_orientation_accel_deg_s2, or KRL's "
        "$ACC.ORI1)");
  return angle_rad * path.max_accel_mm_s2 / max_accel_rad_s2;
}

PathItem make_turn_on_spot(const TurnOnSpotInput& in) {
  const double angle = in.from.angularDistance(in.to);
  if (!(angle >= kMinTurnRad)) throw std::invalid_argument("a turn on the spot needs a turn");
  const double length = turn_on_spot_length(angle, in.max_accel_rad_s2, in.path);
  PathItem item;
  item.curve = std::make_unique<Line>(in.point, in.point + Eigen::Vector3d(length, 0, 0));
  item.table = std::make_unique<ArcLengthTable>(*item.curve);
  item.orientation = std::make_unique<ScrewOrientation>(in.from, in.to, length);
  item.turn_on_spot = true;
  item.exact_stop = true;
  item.max_orientation_speed_rad_s = in.max_speed_rad_s;
  item.line = in.line;
  return item;
}

}  // namespace nurbsd::planner
