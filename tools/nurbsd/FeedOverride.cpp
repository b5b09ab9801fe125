#include "tools/nurbsd/FeedOverride.hpp"

#include <charconv>
#include <cmath>

#include <fmt/format.h>

namespace nurbsd::daemon {

FeedOverride FeedOverride::parse(std::string_view text) {
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [stop, ec] = std::from_chars(text.data(), end, value, std::chars_format::fixed);
  if (text.empty() || ec != std::errc{} || stop != end || !std::isfinite(value)) {
    return {1.0, fmt::format("override '{}' is not a number (expected a factor from {} to {})", text, min, max)};
  }
  if (value < min || value > max) {
    return {1.0, fmt::format("override {} is outside {} to {}", value, min, max)};
  }
  return {value, {}};
}

}  // namespace nurbsd::daemon
