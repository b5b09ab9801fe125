#pragma once
// The argument of `spindle-override`: a percentage of the programmed speed from 50 to 120, as the
// spindle override of a LinuxCNC or Fanuc panel spans.
#include <string>
#include <string_view>

namespace nurbsd::daemon {

struct SpindleOverride {
  static constexpr double min_percent = 50.0;
  static constexpr double max_percent = 120.0;

  double factor = 1.0;  // percent / 100
  std::string error;    // empty when `factor` is valid

  static SpindleOverride parse(std::string_view text);
};

}  // namespace nurbsd::daemon
