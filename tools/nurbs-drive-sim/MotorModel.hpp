#pragma once
// A servo axis as the drive's position loop sees it: a proportional position loop with
// velocity feed-forward, whose velocity and acceleration are bounded, so a commanded path the
// axis cannot follow builds up a real following error. Positions in counts.
//
// Like a real drive, the loop runs faster than the CSP cycle (kLoopPeriodS) and interpolates
// linearly between the targets; so its stability does not depend on the master's cycle time.
#include <cstdint>

namespace nurbsd::drive_sim {

class MotorModel {
 public:
  struct Limits {
    double max_velocity = 0;      // counts/s
    double max_acceleration = 0;  // counts/s^2
  };

  static constexpr double kLoopPeriodS = 250e-6;  // 4 kHz position loop

  explicit MotorModel(double position_gain_per_s = 200.0) : gain_(position_gain_per_s) {}

  double position() const { return position_; }
  double velocity() const { return velocity_; }
  // The last step had to cut its velocity or acceleration to the limits.
  bool limited() const { return limited_; }

  // Holds the axis where it is (brake engaged or power off).
  void hold();
  // Places the axis (power-on position).
  void place(double position);
  // Resets the loop's memory of the last target (on entering a mode that follows a target).
  void start_following() { last_target_ = position_; }
  // One CSP cycle of dt seconds towards target (several loop periods).
  void follow(double target, double dt, const Limits& limits);
  // One cycle of dt seconds towards velocity (profile velocity mode), at most limits.max_acceleration
  // of change; the position follows.
  void run_at(double velocity, double dt, const Limits& limits);
  // One cycle of braking at deceleration; true once the axis stands still.
  bool brake(double deceleration, double dt);

 private:
  void loop_period(double target, double h, const Limits& limits);
  void integrate(double wanted_velocity, double dt, const Limits& limits);

  double gain_;
  double position_ = 0;
  double velocity_ = 0;
  double last_target_ = 0;
  bool limited_ = false;
};

}  // namespace nurbsd::drive_sim
