#include "planner/joints/JointMove.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace nurbsd::planner {

void JointMove::at(double fraction, kinematics::JointVector& q) const {
  const double f = std::clamp(fraction, 0.0, 1.0);
  q = start + f * (target - start);
}

double JointMove::largest_step() const { return (target - start).cwiseAbs().maxCoeff(); }

double joint_move_length(const JointMove& move, const JointMoveInput& in) {
  const auto n = static_cast<Eigen::Index>(in.joints.size());
  if (move.start.size() != n || move.target.size() != n)
    throw std::invalid_argument(fmt::format("joint move of {} joints on a machine of {}", move.start.size(), n));
  double length = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const kinematics::JointLimit& j = in.joints[static_cast<std::size_t>(i)];
    const double vs = in.velocity_share[static_cast<std::size_t>(i)];
    const double as = in.accel_share[static_cast<std::size_t>(i)];
    if (!(vs > 0.0 && vs <= 1.0) || !(as > 0.0 && as <= 1.0))
      throw std::invalid_argument(fmt::format("joint {}: speed and acceleration shares must be in (0, 1]", j.name));
    const double step = std::abs(move.target[i] - move.start[i]);
    if (step == 0.0) continue;
    if (!std::isfinite(j.max_velocity) || !std::isfinite(j.max_accel) || j.max_velocity <= 0 || j.max_accel <= 0)
      throw std::invalid_argument(fmt::format("joint {}: a joint move needs its speed and acceleration limits", j.name));
    length = std::max(length, step * std::max(in.path.max_feed_mm_s / (vs * j.max_velocity),
                                              in.path.max_accel_mm_s2 / (as * j.max_accel)));
  }
  return length;
}

}  // namespace nurbsd::planner
