#include "tools/nurbsd/MachineName.hpp"

#include <fmt/format.h>

#include "hal/dds/SampleCheck.hpp"

namespace nurbsd::daemon {

std::string machine_name_problem(const std::string& name) {
  if (name.empty() || name.size() > hal::SampleLimits::machine_chars) {
    return fmt::format("1 to {} characters", hal::SampleLimits::machine_chars);
  }
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
                    c == '_' || c == '.';
    if (!ok) return "only letters, digits, '-', '_' and '.'";
  }
  return {};
}

}  // namespace nurbsd::daemon
