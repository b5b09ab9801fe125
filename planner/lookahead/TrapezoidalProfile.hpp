#pragma once
// Acceleration-limited speed along a path length: accelerate at a_max, cruise at v_max, decelerate at
// a_max; triangular when v_max is not reached. Any start speed to any end speed, never above a limit.

#include "planner/lookahead/ProfileResult.hpp"
#include "planner/lookahead/VelocityProfile.hpp"

namespace nurbsd::planner {

class TrapezoidalProfile final : public VelocityProfile {
 public:
  struct Input {
    double length = 0.0;   // mm
    double v_start = 0.0;  // mm/s
    double v_end = 0.0;    // mm/s
    ProfileLimits limits;  // v_max and a_max used
  };

  // Plans input into out; on failure out is left unchanged and the result says why (for an unreachable
  // end speed, with the reachable one, so the caller can re-plan its neighbours).
  static ProfileResult calculate(const Input& input, TrapezoidalProfile& out);

  double duration() const override { return t1_ + t2_ + t3_; }
  double length() const override { return length_; }
  PathState at(double t) const override;

  double peak_speed() const { return v_peak_; }
  double accel_time() const { return t1_; }
  double cruise_time() const { return t2_; }
  double decel_time() const { return t3_; }

 private:
  double length_ = 0.0;
  double v_start_ = 0.0;
  double v_end_ = 0.0;
  double v_peak_ = 0.0;
  double a_ = 0.0;
  double t1_ = 0.0;
  double t2_ = 0.0;
  double t3_ = 0.0;
};

}  // namespace nurbsd::planner
