#include "tools/nurbsd/SpindleOverride.hpp"

#include <charconv>
#include <cmath>

#include <fmt/format.h>

namespace nurbsd::daemon {

SpindleOverride SpindleOverride::parse(std::string_view text) {
  if (text.ends_with('%')) text.remove_suffix(1);
  double percent = 0.0;
  const char* end = text.data() + text.size();
  const auto [stop, ec] = std::from_chars(text.data(), end, percent, std::chars_format::fixed);
  if (text.empty() || ec != std::errc{} || stop != end || !std::isfinite(percent))
    return {1.0, fmt::format("spindle override '{}' is not a number (expected a percentage from {} to {})", text,
                             min_percent, max_percent)};
  if (percent < min_percent || percent > max_percent)
    return {1.0, fmt::format("spindle override {} % is outside {} to {} %", percent, min_percent, max_percent)};
  return {percent / 100.0, {}};
}

}  // namespace nurbsd::daemon
