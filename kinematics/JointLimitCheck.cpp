#include "kinematics/JointLimitCheck.hpp"

#include <cmath>
#include <sstream>

namespace nurbsd::kinematics {

JointLoad joint_load(std::span<const JointLimit> limits, const JointMotion& motion) {
  JointLoad load;
  for (int i = 0; i < static_cast<int>(limits.size()); ++i) {
    const double by_speed = std::abs(motion.velocity[i]) / limits[i].max_velocity;
    const double by_accel = std::sqrt(std::abs(motion.acceleration[i]) / limits[i].max_accel);
    if (by_speed > load.factor) load = {by_speed, i, false};
    if (by_accel > load.factor) load = {by_accel, i, true};
  }
  return load;
}

std::string describe(const JointLoad& load, std::span<const JointLimit> limits, const JointMotion& motion) {
  if (load.joint < 0) return "no joint moves";
  const JointLimit& j = limits[load.joint];
  std::ostringstream out;
  out << "joint '" << j.name << "' needs ";
  if (load.by_acceleration)
    out << to_user_units(j, std::abs(motion.acceleration[load.joint])) << ' ' << user_unit(j) << "/s^2, limit "
        << to_user_units(j, j.max_accel) << ' ' << user_unit(j) << "/s^2";
  else
    out << to_user_units(j, std::abs(motion.velocity[load.joint])) << ' ' << user_unit(j) << "/s, limit "
        << to_user_units(j, j.max_velocity) << ' ' << user_unit(j) << "/s";
  return out.str();
}

}  // namespace nurbsd::kinematics
