#pragma once
// The limits one planned path must keep: the machine's cycle and chord tolerance, the path's
// speed, acceleration and jerk, and each machine axis's speed, acceleration and jerk (X, Y, Z in
// machine coordinates; infinite for a machine whose Cartesian axes are not motors).

#include <array>
#include <limits>
#include <string>

namespace nurbsd::planner {

struct AxisLimit {
  double max_velocity = std::numeric_limits<double>::infinity();  // mm/s
  double max_accel = std::numeric_limits<double>::infinity();     // mm/s^2
  double max_jerk = std::numeric_limits<double>::infinity();      // mm/s^3
};

struct MotionLimits {
  double cycle_s = 1e-3;
  double tolerance_mm = 0.005;     // chord error d
  double max_feed_mm_s = 250.0;    // path speed, also the rapid speed
  double max_accel_mm_s2 = 1500.0;
  double max_jerk_mm_s3 = 50000.0;
  std::array<AxisLimit, 3> axes{};
  // Of the tool orientation, for moves that carry one ([path] max_orientation_deg_s); +inf: none.
  double max_orientation_rad_s = std::numeric_limits<double>::infinity();
  // Of a turn on the spot ([path] max_orientation_accel_deg_s2; KRL's $ACC.ORI1 may lower it); +inf: none,
  // and a turn on the spot is then refused.
  double max_orientation_accel_rad_s2 = std::numeric_limits<double>::infinity();
};

// Empty when usable, else what is wrong: every value finite and > 0 (axes may be infinite), and
// the path acceleration and jerk below every axis's: on a line along an axis all of the path's
// goes into that axis, and on a curve the axis needs some more for the turning (AxisJerkLimit);
// the orientation limit > 0 (may be infinite).
std::string check_limits(const MotionLimits& limits);

}  // namespace nurbsd::planner
