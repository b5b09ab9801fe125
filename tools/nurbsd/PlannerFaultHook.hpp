#pragma once
// A planner failure on purpose, for the fault tests only: nurbsd reads NURBSD_TEST_PLANNER_FAULT
// ("throw@T", "hang@T" or "unreachable@T", T in seconds of plan time) and says so in its log. throw: the
// planning thread throws; hang: it stops making progress (the watchdog's case); unreachable: it hands
// the loop a setpoint the inverse kinematics must refuse.
#include <optional>
#include <string>
#include <string_view>

namespace nurbsd::daemon {

struct PlannerFaultHook {
  enum class Kind { none, throw_error, hang, unreachable };
  Kind kind = Kind::none;
  double at_s = 0.0;

  bool due(double plan_time_s) const { return kind != Kind::none && plan_time_s >= at_s; }
  // Throws std::invalid_argument naming what is wrong.
  static PlannerFaultHook parse(std::string_view text);
  // From the environment; none when NURBSD_TEST_PLANNER_FAULT is unset.
  static PlannerFaultHook from_environment();
  std::string describe() const;
};

}  // namespace nurbsd::daemon
