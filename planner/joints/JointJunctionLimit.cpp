#include "planner/joints/JointJunctionLimit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace nurbsd::planner {

double joint_junction_speed_limit(const JointRates& in, const JointRates& out,
                                  std::span<const kinematics::JointLimit> joints, const KinkPath& path) {
  double v = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const auto i = static_cast<Eigen::Index>(j);
    const CoordinateKink kink{std::abs(out.dq[i] - in.dq[i]), std::max(std::abs(in.dq[i]), std::abs(out.dq[i])),
                              std::max(std::abs(in.ddq[i]), std::abs(out.ddq[i]))};
    v = std::min(v, kink_speed_limit(kink, joints[j].max_accel, joints[j].max_jerk, path));
  }
  return v;
}

}  // namespace nurbsd::planner
