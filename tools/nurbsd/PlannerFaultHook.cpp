#include "tools/nurbsd/PlannerFaultHook.hpp"

#include <cstdlib>
#include <stdexcept>

#include <fmt/format.h>

namespace nurbsd::daemon {

PlannerFaultHook PlannerFaultHook::parse(std::string_view text) {
  const auto at = text.find('@');
  const std::string_view what = text.substr(0, at);
  PlannerFaultHook hook;
  if (what == "throw") hook.kind = Kind::throw_error;
  else if (what == "hang") hook.kind = Kind::hang;
  else if (what == "unreachable") hook.kind = Kind::unreachable;
  else
    throw std::invalid_argument(fmt::format("NURBSD_TEST_PLANNER_FAULT='{}': expected throw@T, hang@T or unreachable@T", text));
  if (at != std::string_view::npos) {
    const std::string seconds(text.substr(at + 1));
    char* end = nullptr;
    hook.at_s = std::strtod(seconds.c_str(), &end);
    if (seconds.empty() || *end != '\0' || !(hook.at_s >= 0))
      throw std::invalid_argument(fmt::format("NURBSD_TEST_PLANNER_FAULT='{}': T must be seconds >= 0", text));
  }
  return hook;
}

PlannerFaultHook PlannerFaultHook::from_environment() {
  const char* text = std::getenv("NURBSD_TEST_PLANNER_FAULT");
  return text && *text ? parse(text) : PlannerFaultHook{};
}

std::string PlannerFaultHook::describe() const {
  const char* what = kind == Kind::throw_error ? "throws" : kind == Kind::hang ? "hangs" : "hands over an unreachable setpoint";
  return fmt::format("the planner {} at {:.3f} s of every job", what, at_s);
}

}  // namespace nurbsd::daemon
