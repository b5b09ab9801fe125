#include "planner/limits/MoveSpeedLimits.hpp"

#include <algorithm>
#include <cmath>

#include "planner/limits/CurveSpeedLimit.hpp"
#include "planner/limits/OrientationSpeedLimit.hpp"

namespace nurbsd::planner {

namespace {

// Both are per interval of one table, so entry k of each covers the same stretch.
void tighten(std::vector<SpeedLimitInterval>& limits, const std::vector<SpeedLimitInterval>& more) {
  for (std::size_t k = 0; k < limits.size(); ++k) limits[k].v_max = std::min(limits[k].v_max, more[k].v_max);
}

}  // namespace

std::vector<SpeedLimitInterval> move_speed_limits(const ArcLengthTable& table, const RotationalInterpolation* orientation,
                                                  int line, const MotionLimits& limits,
                                                  double program_max_orientation_rad_s, JointSpeedLimit* joints,
                                                  bool turn_on_spot) {
  std::vector<SpeedLimitInterval> out = curve_speed_limits(table, limits);
  const double w = std::min(limits.max_orientation_rad_s, program_max_orientation_rad_s);
  if (orientation && std::isfinite(w)) tighten(out, orientation_speed_limits(*orientation, table, w));
  if (joints) tighten(out, joints->limits(table, orientation, line, turn_on_spot));
  return out;
}

}  // namespace nurbsd::planner
