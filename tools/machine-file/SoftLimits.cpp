#include "tools/machine-file/SoftLimits.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "kinematics/GantryXyz.hpp"

namespace nurbsd::machine {

std::string axis_label(const kinematics::MachineKinematics& kinematics, std::size_t joint) {
  if (const auto* gantry = dynamic_cast<const kinematics::GantryXyz*>(kinematics.kinematics.get()))
    return std::string(1, "XYZ"[gantry->motors()[joint].axis]);
  return kinematics.kinematics->joints()[joint].name;
}

std::optional<SoftLimitViolation> SoftLimits::check(const kinematics::JointVector& q, const kinematics::JointVector& start) const {
  for (std::size_t j = 0; j < joints_.size() && Eigen::Index(j) < q.size(); ++j) {
    const double v = q[Eigen::Index(j)];
    const double from = Eigen::Index(j) < start.size() ? start[Eigen::Index(j)] : v;
    // A rounding of the last digits at the limit itself is on it, not beyond.
    constexpr double on_the_limit = 1e-9;
    if (v < std::min(joints_[j].min, from) - on_the_limit) return SoftLimitViolation{j, v, joints_[j].min};
    if (v > std::max(joints_[j].max, from) + on_the_limit) return SoftLimitViolation{j, v, joints_[j].max};
  }
  return std::nullopt;
}

std::string SoftLimits::describe(const SoftLimitViolation& v, const kinematics::MachineKinematics& kinematics) const {
  const kinematics::JointLimit& limit = kinematics.kinematics->joints()[v.joint];
  const std::string label = axis_label(kinematics, v.joint);
  const bool gantry = dynamic_cast<const kinematics::GantryXyz*>(kinematics.kinematics.get()) != nullptr;
  const std::string who = !gantry             ? fmt::format("joint '{}'", label)
                          : label == limit.name ? fmt::format("axis {}", label)
                                                : fmt::format("axis {} (motor '{}')", label, limit.name);
  return fmt::format("{} at {:.3f} {} is beyond its soft limit {:.3f} {}", who, kinematics::to_user_units(limit, v.value),
                     kinematics::user_unit(limit), kinematics::to_user_units(limit, v.bound), kinematics::user_unit(limit));
}

}  // namespace nurbsd::machine
