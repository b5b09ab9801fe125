#include "tools/nurbs-drive-sim/HomingProcedure.hpp"

#include <algorithm>
#include <cmath>

namespace nurbsd::drive_sim {

void HomingProcedure::hold(double motor_position) {
  if (phase_ != Phase::done) phase_ = Phase::not_started;
  demand_ = motor_position;
  velocity_ = 0;
}

void HomingProcedure::start(const HomingParameters& p, double motor_position, const LimitSwitches& switches) {
  parameters_ = p;
  demand_ = motor_position;
  velocity_ = 0;
  if (!supported(p.method)) return fail();
  if (p.method == 35 || p.method == 37) {
    shift_ = p.home_offset - motor_position;
    phase_ = Phase::done;
    return;
  }
  const bool negative = p.method == 17;
  const auto& edge = negative ? switches.negative : switches.positive;
  if (!edge || p.search_speed <= 0 || p.zero_speed <= 0 || p.acceleration <= 0) return fail();
  // Already on the switch: only the way back to its edge.
  const bool on_switch = negative ? motor_position <= *edge : motor_position >= *edge;
  phase_ = on_switch ? Phase::backing_off : Phase::searching;
}

void HomingProcedure::interrupt() {
  if (phase_ == Phase::searching || phase_ == Phase::backing_off || phase_ == Phase::attained)
    phase_ = Phase::interrupted;
}

void HomingProcedure::ramp(double wanted, double dt) {
  const double dv = parameters_.acceleration * dt;
  const double v = velocity_ + std::clamp(wanted - velocity_, -dv, dv);
  demand_ += 0.5 * (velocity_ + v) * dt;
  velocity_ = v;
}

double HomingProcedure::step(double dt, double motor_position, const LimitSwitches& switches) {
  const bool negative = parameters_.method == 17;
  const double toward = negative ? -1.0 : 1.0;  // toward the switch
  switch (phase_) {
    case Phase::searching: {
      ramp(toward * parameters_.search_speed, dt);
      const double edge = negative ? *switches.negative : *switches.positive;
      if (negative ? motor_position <= edge : motor_position >= edge) phase_ = Phase::backing_off;
      break;
    }
    case Phase::backing_off: {
      ramp(-toward * parameters_.zero_speed, dt);
      const double edge = negative ? *switches.negative : *switches.positive;
      // The drive latches the position where the switch opens, moving away from it.
      if (velocity_ * toward < 0 && (negative ? motor_position > edge : motor_position < edge)) {
        shift_ = parameters_.home_offset - edge;
        phase_ = Phase::attained;
      }
      break;
    }
    case Phase::attained:
    case Phase::interrupted:
    case Phase::failed:
      ramp(0.0, dt);
      if (phase_ == Phase::attained && velocity_ == 0 && std::abs(demand_ - motor_position) < 0.5) phase_ = Phase::done;
      break;
    case Phase::not_started:
    case Phase::done: break;
  }
  return demand_;
}

std::uint16_t HomingProcedure::status_bits() const {
  constexpr std::uint16_t target_reached = 1u << 10, attained = 1u << 12, error = 1u << 13;
  switch (phase_) {
    case Phase::not_started:
    case Phase::interrupted: return target_reached;
    case Phase::searching:
    case Phase::backing_off: return 0;
    case Phase::attained: return attained;
    case Phase::done: return attained | target_reached;
    case Phase::failed: return velocity_ == 0 ? error | target_reached : error;
  }
  return 0;
}

}  // namespace nurbsd::drive_sim
