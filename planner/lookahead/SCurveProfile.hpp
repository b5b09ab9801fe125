#pragma once
// Jerk-limited motion along a path length: up to seven constant-jerk phases (ramp up, cruise,
// ramp down) from a start speed to an end speed, both at zero acceleration. Time-optimal within
// that shape. Same face as TrapezoidalProfile (an Input in, a ProfileResult and the profile
// out); the profile is a plain value and at(t) does not allocate.

#include <array>

#include "planner/lookahead/ProfileResult.hpp"
#include "planner/lookahead/VelocityProfile.hpp"

namespace nurbsd::planner {

// One constant-jerk piece, with the state it starts from.
struct SCurvePhase {
  double t0 = 0.0;  // start time within the profile
  double duration = 0.0;
  PathState start;  // s, v, a at t0; j is the jerk during the phase
};

class SCurveProfile final : public VelocityProfile {
 public:
  static constexpr int max_phases = 7;

  struct Input {
    double length = 0.0;   // mm, >= 0
    double v_start = 0.0;  // mm/s, in [0, v_max]
    double v_end = 0.0;    // mm/s, in [0, v_max]
    ProfileLimits limits;  // v_max, a_max, j_max all used
  };

  // Plans the time-optimal profile for input into out; on failure out is left unchanged and
  // the result says why (for an unreachable end speed, with the reachable one, so that the
  // caller can re-plan its neighbours). Never overshoots the asked end speed.
  static ProfileResult calculate(const Input& input, SCurveProfile& out);

  SCurveProfile() = default;  // zero length, zero duration, at rest

  double duration() const override { return duration_; }
  double length() const override { return length_; }
  PathState at(double t) const override;

  double start_speed() const { return phases_[0].start.v; }
  double end_speed() const { return end_.v; }
  double peak_speed() const { return peak_speed_; }
  int phase_count() const { return phase_count_; }
  const SCurvePhase& phase(int i) const { return phases_[i]; }
  const PathState& end_state() const { return end_; }

  // The profile up to t, then the shortest jerk phase that brings the acceleration back to
  // zero. The result ends at zero acceleration; used to re-plan from a state in the middle of a
  // ramp without waiting for the ramp to finish.
  SCurveProfile released_at(double t) const;
  // The time at which the profile has covered path length s (s clamped to [0, length()]); a
  // bounded bracketed Newton solve inside one phase.
  double time_at_length(double s) const;
  // Speed where the profile has covered s; closed form in the cruise and constant-acceleration
  // phases, the bounded solve of time_at_length only inside jerk phases.
  double speed_at_length(double s) const;
  // The first time >= t at which the acceleration is zero (a phase end), or duration().
  double next_rest_time(double t) const;

  // Path length needed to change the speed from v0 to v1 with zero acceleration at both ends:
  // the single ramp at full jerk (and acceleration), no cruise. Symmetric in v0 and v1.
  static double ramp_length(double v0, double v1, double a_max, double j_max);
  // Largest speed v_hi >= v_lo with ramp_length(v_lo, v_hi) <= length: how fast one may be at
  // one end of a stretch of that length when the other end is at v_lo. Closed form.
  static double max_ramp_speed(double v_lo, double length, double a_max, double j_max);

 private:
  friend class SCurveBuilder;

  std::array<SCurvePhase, max_phases> phases_{};
  int phase_count_ = 0;
  double duration_ = 0.0;
  double length_ = 0.0;
  double peak_speed_ = 0.0;
  PathState end_;
};

}  // namespace nurbsd::planner
