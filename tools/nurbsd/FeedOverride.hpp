#pragma once
// The argument of `override`: a plain decimal factor from 0 to 2.
#include <optional>
#include <string>
#include <string_view>

namespace nurbsd::daemon {

struct FeedOverride {
  static constexpr double min = 0.0;
  static constexpr double max = 2.0;

  double factor = 1.0;
  std::string error;  // empty when `factor` is valid

  static FeedOverride parse(std::string_view text);
};

}  // namespace nurbsd::daemon
