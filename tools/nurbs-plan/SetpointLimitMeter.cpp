#include "SetpointLimitMeter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <stdexcept>

#include <fmt/format.h>

#include "planner/joints/SetpointJoints.hpp"

namespace nurbsd::plan {

namespace {

constexpr double rounding_ulps = 64.0 * std::numeric_limits<double>::epsilon();

// k-th difference at the newest of x[0..k] (oldest first).
template <typename T>
T difference(const std::vector<T>& x, int k) {
  const std::size_t n = x.size() - 1;
  if (k == 1) return x[n] - x[n - 1];
  if (k == 2) return x[n] - 2.0 * x[n - 1] + x[n - 2];
  return x[n] - 3.0 * x[n - 1] + 3.0 * x[n - 2] - x[n - 3];
}

}  // namespace

SetpointLimitMeter::SetpointLimitMeter(const kinematics::MachineKinematics& machine, const planner::MotionLimits& limits)
    : machine_(&machine), limits_(limits) {
  const kinematics::Kinematics& k = *machine.kinematics;
  auto reading = [&](const std::string& kind, double limit, const std::string& unit) -> LimitReading* {
    if (!std::isfinite(limit)) return nullptr;
    LimitReading& r = readings_[kind];
    r.limit = limit;
    r.unit = unit;
    return &r;
  };
  cartesian_ = k.cartesian_dof() != 6;
  if (cartesian_) {
    // A gantry's motors are its axes, mapped by a sign and an offset: the axes' differences are
    // theirs, and the travel is the kinematics' to check, not a cycle's.
    const char* names[] = {"X", "Y", "Z"};
    for (std::size_t i = 0; i < 3; ++i) {
      const planner::AxisLimit& a = limits.axes[i];
      joints_.push_back({reading(std::string(names[i]) + " speed", a.max_velocity, "mm/s"),
                         reading(std::string(names[i]) + " acceleration", a.max_accel, "mm/s^2"),
                         reading(std::string(names[i]) + " jerk", a.max_jerk, "mm/s^3"), 1.0});
      for (LimitReading* r : {joints_.back().speed, joints_.back().accel, joints_.back().jerk})
        if (r) r->joint = true;
    }
  }
  for (const kinematics::JointLimit& j : cartesian_ ? std::span<const kinematics::JointLimit>() : k.joints()) {
    const double scale = kinematics::to_user_units(j, 1.0);
    const std::string u = kinematics::user_unit(j);
    joints_.push_back({reading(j.name + " speed", j.max_velocity * scale, u + "/s"),
                       reading(j.name + " acceleration", j.max_accel * scale, u + "/s^2"),
                       reading(j.name + " jerk", j.max_jerk * scale, u + "/s^3"), scale});
    for (LimitReading* r : {joints_.back().speed, joints_.back().accel, joints_.back().jerk})
      if (r) r->joint = true;
  }
  path_speed_ = reading("path speed", limits.max_feed_mm_s, "mm/s");
  path_accel_ = reading("path acceleration", limits.max_accel_mm_s2, "mm/s^2");
  path_jerk_ = reading("path jerk", limits.max_jerk_mm_s3, "mm/s^3");
  chord_error_ = reading("chord error", limits.tolerance_mm, "mm");
  seed_ = kinematics::JointVector::Zero(k.joint_count());
}

void SetpointLimitMeter::set_override(double factor) {
  allowed_override_ = std::max(override_, factor);
  override_ = factor;
}

void SetpointLimitMeter::note(LimitReading& r, double value, double limit, double noise, const planner::PathSetpoint& sp) {
  const double ratio = limit > 0.0 ? value / limit : (value > noise ? std::numeric_limits<double>::infinity() : 0.0);
  // An excess beyond rounding is never replaced by a larger ratio that is rounding only.
  const bool exceeds = value - limit > 1e-9 * limit + noise;
  if (ratio > r.ratio && (exceeds || !r.exceeded())) {
    r.ratio = ratio, r.value = value, r.limit = limit, r.noise = noise, r.line = sp.line, r.t = sp.t;
  }
}

void SetpointLimitMeter::add(const planner::PathSetpoint& sp) {
  const kinematics::Kinematics& k = *machine_->kinematics;
  kinematics::JointVector q;
  if (cartesian_) q = sp.machine;
  else if (const kinematics::IkResult r = planner::setpoint_joints(sp, k, machine_->tool_orientation, seed_, q); !r)
    throw std::runtime_error(fmt::format("the machine cannot reach ({:.3f}, {:.3f}, {:.3f}) mm: {}", sp.machine.x(),
                                         sp.machine.y(), sp.machine.z(), kinematics::describe(r, k)));
  seed_ = q;
  if (q_.size() == 4) q_.erase(q_.begin()), s_.erase(s_.begin()), feed_.erase(feed_.begin());
  q_.push_back(q);
  s_.push_back(sp.path.s);
  feed_.push_back(sp.feed_mm_s);
  ++count_;
  const double h = limits_.cycle_s;
  if (chord_error_) note(*chord_error_, chord_.add(sp), limits_.tolerance_mm, 0.0, sp);
  for (int order = 1; order <= 3 && order < int(q_.size()); ++order) {
    const double per = std::pow(h, order), rounding = std::pow(2.0, order) / per;
    const kinematics::JointVector d = difference(q_, order) / per;
    for (std::size_t j = 0; j < joints_.size(); ++j) {
      LimitReading* r = order == 1 ? joints_[j].speed : order == 2 ? joints_[j].accel : joints_[j].jerk;
      if (!r) continue;
      const auto i = static_cast<Eigen::Index>(j);
      double magnitude = 0.0;
      for (const auto& x : q_) magnitude = std::max(magnitude, std::abs(x[i]));
      note(*r, std::abs(d[i]) * joints_[j].scale, r->limit, rounding * rounding_ulps * std::max(magnitude, 1.0) * joints_[j].scale, sp);
    }
    const double ds = std::abs(difference(s_, order)) / per;
    const double s_noise = rounding * rounding_ulps * std::max(std::abs(s_.back()), 1.0);
    if (order == 1 && path_speed_) {
      // The chord of one cycle may span two segments: the faster feed of the two bounds it.
      const double feed = std::max(feed_[feed_.size() - 1], feed_[feed_.size() - 2]);
      note(*path_speed_, ds, std::min(limits_.max_feed_mm_s, feed * allowed_override_), s_noise, sp);
    } else if (order == 2 && path_accel_) {
      note(*path_accel_, ds, limits_.max_accel_mm_s2, s_noise, sp);
    } else if (order == 3 && path_jerk_) {
      note(*path_jerk_, ds, limits_.max_jerk_mm_s3, s_noise, sp);
    }
  }
}

std::map<std::string, LimitReading>::const_iterator SetpointLimitMeter::worst_exceeded(bool joints) const {
  auto worst = readings_.end();
  for (auto it = readings_.begin(); it != readings_.end(); ++it)
    if (it->second.exceeded() && (joints || !it->second.joint) && (worst == readings_.end() || it->second.ratio > worst->second.ratio)) worst = it;
  return worst;
}

}  // namespace nurbsd::plan
