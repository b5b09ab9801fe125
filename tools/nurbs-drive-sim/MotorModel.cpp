#include "tools/nurbs-drive-sim/MotorModel.hpp"

#include <algorithm>
#include <cmath>

namespace nurbsd::drive_sim {

void MotorModel::hold() {
  velocity_ = 0;
  limited_ = false;
  last_target_ = position_;
}

void MotorModel::place(double position) {
  position_ = position;
  hold();
}

void MotorModel::follow(double target, double dt, const Limits& limits) {
  const int periods = std::max(1, int(std::ceil(dt / kLoopPeriodS - 1e-9)));
  const double h = dt / periods;
  const double start = last_target_;
  bool limited = false;
  for (int i = 1; i <= periods; ++i) {
    loop_period(start + (target - start) * i / periods, h, limits);
    limited = limited || limited_;
  }
  limited_ = limited;
}

void MotorModel::loop_period(double target, double h, const Limits& limits) {
  // Feed-forward moves the axis by this period's step of the target; the proportional term
  // corrects the error left from before it, so a ramp is followed without steady error.
  const double feed_forward = (target - last_target_) / h;
  const double error = last_target_ - position_;
  last_target_ = target;
  // The correction is capped at sqrt(a |e|), a braking curve at half the acceleration limit, so
  // that closing an error never needs more deceleration than the axis has: no overshoot.
  double correction = gain_ * error;
  if (limits.max_acceleration > 0) {
    const double reachable = std::sqrt(limits.max_acceleration * std::abs(error));
    correction = std::clamp(correction, -reachable, reachable);
  }
  integrate(feed_forward + correction, h, limits);
}

void MotorModel::integrate(double wanted_velocity, double dt, const Limits& limits) {
  limited_ = false;
  double v = wanted_velocity;
  if (limits.max_velocity > 0 && std::abs(v) > limits.max_velocity) {
    v = std::copysign(limits.max_velocity, v);
    limited_ = true;
  }
  if (limits.max_acceleration > 0) {
    const double dv_max = limits.max_acceleration * dt;
    if (std::abs(v - velocity_) > dv_max) {
      v = velocity_ + std::copysign(dv_max, v - velocity_);
      limited_ = true;
    }
  }
  // Trapezoidal integration of the velocity over the cycle.
  position_ += 0.5 * (velocity_ + v) * dt;
  velocity_ = v;
}

void MotorModel::run_at(double velocity, double dt, const Limits& limits) {
  integrate(velocity, dt, limits);
  last_target_ = position_;
}

bool MotorModel::brake(double deceleration, double dt) {
  limited_ = false;
  const double dv = deceleration * dt;
  if (deceleration <= 0 || std::abs(velocity_) <= dv) {
    position_ += 0.5 * velocity_ * dt;
    hold();
    return true;
  }
  const double v = velocity_ - std::copysign(dv, velocity_);
  position_ += 0.5 * (velocity_ + v) * dt;
  velocity_ = v;
  last_target_ = position_;
  return false;
}

}  // namespace nurbsd::drive_sim
