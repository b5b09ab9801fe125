#pragma once
// What planning a velocity profile says back: success, or why not and what would have been possible.

#include <string>

namespace nurbsd::planner {

enum class ProfileStatus {
  ok,
  end_speed_unreachable,  // the length is too short to reach v_end from v_start within a_max
  invalid_input,          // a negative length, non-finite value, missing limit, speed above v_max, ...
};

struct ProfileResult {
  ProfileStatus status = ProfileStatus::ok;
  // For end_speed_unreachable: the end speed closest to the asked one that the length allows, mm/s.
  double reachable_end_speed = 0.0;
  std::string message;  // empty when ok

  bool ok() const { return status == ProfileStatus::ok; }
};

}  // namespace nurbsd::planner
