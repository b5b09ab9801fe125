#include "hal/SpindleDrive.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace nurbsd::hal {

void SpindleDrive::on_feedback(std::uint16_t statusword, std::int32_t velocity_actual) {
  statusword_ = statusword;
  velocity_actual_ = velocity_actual;
  heard_ = true;
}

bool SpindleDrive::faulted() const {
  const Cia402State s = machine_.state();
  return s == Cia402State::fault || s == Cia402State::fault_reaction_active;
}

CspCommand SpindleDrive::command(double rpm) const {
  CspCommand c;
  c.controlword = controlword_;
  if (!enabled() || !std::isfinite(rpm)) return c;
  const double limited = std::clamp(rpm, -mapping_.max_rpm, mapping_.max_rpm);
  constexpr double int32_max = std::numeric_limits<std::int32_t>::max();
  c.target_position = std::int32_t(std::clamp(std::round(limited * mapping_.counts_per_rpm), -int32_max, int32_max));
  return c;
}

}  // namespace nurbsd::hal
