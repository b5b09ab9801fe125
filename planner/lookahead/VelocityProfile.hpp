#pragma once
// Motion along a path length s over time: the common face of the trapezoidal and the
// jerk-limited S-curve profiles, so the interpolator and the lookahead take either.

namespace nurbsd::planner {

// Where the profile is at one instant: path length, speed, acceleration and jerk along the path.
struct PathState {
  double s = 0.0;
  double v = 0.0;
  double a = 0.0;
  double j = 0.0;
};

struct ProfileLimits {
  double v_max = 0.0;  // mm/s
  double a_max = 0.0;  // mm/s^2
  double j_max = 0.0;  // mm/s^3 (ignored by the trapezoidal profile)
};

class VelocityProfile {
 public:
  virtual ~VelocityProfile() = default;
  virtual double duration() const = 0;  // s
  virtual double length() const = 0;    // mm
  // State at time t, for t in [0, duration()]; outside it, the state at the nearer end.
  virtual PathState at(double t) const = 0;
};

}  // namespace nurbsd::planner
