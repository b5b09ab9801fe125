#include "kinematics/IkResult.hpp"

#include <sstream>

#include "kinematics/Kinematics.hpp"

namespace nurbsd::kinematics {

std::string describe(const IkResult& result, const Kinematics& kinematics) {
  std::ostringstream out;
  switch (result.status) {
    case IkStatus::ok:
      out << "ok";
      break;
    case IkStatus::unreachable:
      out << "pose is outside the workspace";
      break;
    case IkStatus::joint_limit: {
      const JointLimit& j = kinematics.joints()[result.joint];
      out << "joint '" << j.name << "' would be at " << to_user_units(j, result.value) << ' ' << user_unit(j)
          << ", outside its travel [" << to_user_units(j, j.min) << ", " << to_user_units(j, j.max) << "] "
          << user_unit(j);
      break;
    }
    case IkStatus::not_converged:
      out << "inverse kinematics did not converge (residual " << result.value << ")";
      break;
  }
  return out.str();
}

}  // namespace nurbsd::kinematics
