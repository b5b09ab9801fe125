#include "planner/limits/MotionLimits.hpp"

#include <cmath>

#include <fmt/format.h>

namespace nurbsd::planner {

std::string check_limits(const MotionLimits& l) {
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(l.cycle_s)) return fmt::format("cycle time must be > 0 s, got {}", l.cycle_s);
  if (!positive(l.tolerance_mm)) return fmt::format("tolerance must be > 0 mm, got {}", l.tolerance_mm);
  if (!positive(l.max_feed_mm_s)) return fmt::format("max feed must be > 0 mm/s, got {}", l.max_feed_mm_s);
  if (!positive(l.max_accel_mm_s2)) return fmt::format("max accel must be > 0 mm/s^2, got {}", l.max_accel_mm_s2);
  if (!positive(l.max_jerk_mm_s3)) return fmt::format("max jerk must be > 0 mm/s^3, got {}", l.max_jerk_mm_s3);
  if (!(l.max_orientation_rad_s > 0.0))
    return fmt::format("max orientation speed must be > 0 rad/s, got {}", l.max_orientation_rad_s);
  if (!(l.max_orientation_accel_rad_s2 > 0.0))
    return fmt::format("max orientation acceleration must be > 0 rad/s^2, got {}", l.max_orientation_accel_rad_s2);
  static constexpr const char* names[] = {"X", "Y", "Z"};
  for (int i = 0; i < 3; ++i) {
    const AxisLimit& a = l.axes[static_cast<std::size_t>(i)];
    if (!(a.max_velocity > 0.0) || !(a.max_accel > 0.0) || !(a.max_jerk > 0.0))
      return fmt::format("axis {} limits must be > 0, got {} mm/s, {} mm/s^2 and {} mm/s^3", names[i], a.max_velocity,
                         a.max_accel, a.max_jerk);
    if (!(l.max_accel_mm_s2 < a.max_accel))
      return fmt::format("path acceleration {} mm/s^2 must be below axis {}'s {} mm/s^2 (curves need the rest)",
                         l.max_accel_mm_s2, names[i], a.max_accel);
    if (!(l.max_jerk_mm_s3 < a.max_jerk))
      return fmt::format("path jerk {} mm/s^3 must be below axis {}'s {} mm/s^3 (curves need the rest)",
                         l.max_jerk_mm_s3, names[i], a.max_jerk);
  }
  return {};
}

}  // namespace nurbsd::planner
