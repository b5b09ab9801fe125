#include "tools/machine-file/MachineIo.hpp"

#include <algorithm>
#include <cmath>

namespace nurbsd::machine {

std::uint8_t output_byte(const MachineIo& io, const IoSettings& settings) {
  std::uint32_t bits = 0;
  if (io.mist && settings.mist) bits |= 1u << *settings.mist;
  if (io.flood && settings.flood) bits |= 1u << *settings.flood;
  for (std::size_t p = 0; p < settings.outputs.size(); ++p)
    if (io.outputs & (1u << p)) bits |= 1u << settings.outputs[p];
  return static_cast<std::uint8_t>(bits);
}

bool spindle_at_speed(double commanded_rpm, double actual_rpm, const SpindleSettings& settings) {
  const double tolerance = std::max(1.0, settings.at_speed_percent / 100.0 * std::abs(commanded_rpm));
  return std::abs(actual_rpm - commanded_rpm) <= tolerance;
}

void SpindleModel::step(double commanded_rpm, double dt) {
  const double change = settings_.accel_rpm_s * dt;
  actual_ += std::clamp(commanded_rpm - actual_, -change, change);
}

}  // namespace nurbsd::machine
