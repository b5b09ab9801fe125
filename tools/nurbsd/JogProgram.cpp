#include "tools/nurbsd/JogProgram.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include <fmt/format.h>

#include "interp/krl/KukaFrame.hpp"
#include "kinematics/GantryXyz.hpp"
#include "kinematics/JointRates.hpp"

namespace nurbsd::daemon {

namespace {

std::string upper(std::string s) {
  for (char& c : s) c = char(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

JogProgram refuse(std::string why) {
  JogProgram p;
  p.error = std::move(why);
  return p;
}

// The travel of a gantry axis within the soft limits of every motor on it (machine coordinates).
std::pair<double, double> axis_range(const kinematics::GantryXyz& g, const machine::SoftLimits& soft, int axis) {
  double lo = -INFINITY, hi = INFINITY;
  for (std::size_t j = 0; j < g.motors().size(); ++j) {
    const kinematics::GantryMotor& m = g.motors()[j];
    if (m.axis != axis) continue;
    const machine::SoftLimit s = soft.of(j, g);
    const double a = m.sign * s.min + m.offset, b = m.sign * s.max + m.offset;
    lo = std::max(lo, std::min(a, b));
    hi = std::min(hi, std::max(a, b));
  }
  return {lo, hi};
}

// The target of a jog on a range [lo, hi] from `now`; the error names the axis.
std::optional<double> target_in(const JogCommand& jog, double now, double lo, double hi, const std::string& who,
                                const char* unit, std::string& error) {
  if (jog.distance) {
    const double target = now + *jog.distance;
    // Back towards the soft travel from beyond it is allowed; further out is not.
    if ((target < lo - 1e-9 && target < now) || (target > hi + 1e-9 && target > now)) {
      error = fmt::format("jog {} by {:.3f} {} would end at {:.3f} {}, beyond its soft limit {:.3f} {}", who,
                          *jog.distance, unit, target, unit, target < lo ? lo : hi, unit);
      return std::nullopt;
    }
    return target;
  }
  const double target = jog.speed > 0 ? hi : lo;
  if (jog.speed > 0 ? now >= hi - 1e-6 : now <= lo + 1e-6) {
    error = fmt::format("jog {}: it stands at its soft limit {:.3f} {} in that direction", who, target, unit);
    return std::nullopt;
  }
  return target;
}

JogProgram gantry_jog(const JogCommand& jog, const machine::MachineFile& machine, const kinematics::GantryXyz& g,
                      const kinematics::JointVector& q) {
  const std::string axis = upper(jog.axis);
  if (axis != "X" && axis != "Y" && axis != "Z")
    return refuse(fmt::format("jog: unknown axis '{}' (this gantry has X, Y, Z)", jog.axis));
  if (jog.frame_given && jog.frame == JogCommand::Frame::tool)
    return refuse("jog: a gantry has no tool frame to jog in");
  const int a = axis[0] - 'X';
  double vmax = INFINITY;
  for (std::size_t j = 0; j < g.motors().size(); ++j)
    if (g.motors()[j].axis == a) vmax = std::min(vmax, g.joints()[j].max_velocity);
  vmax = std::min(vmax, machine.limits.max_feed_mm_s);
  const double speed = std::abs(jog.speed);
  if (speed > vmax + 1e-9)
    return refuse(fmt::format("jog {}: speed {:.3f} mm/s is above the axis's {:.3f} mm/s", axis, speed, vmax));
  const Eigen::Vector3d now = g.forward(q).translation();
  const auto [lo, hi] = axis_range(g, machine.soft_limits, a);
  std::string error;
  const auto target = target_in(jog, now[a], lo, hi, "axis " + axis, "mm", error);
  if (!target) return refuse(error);
  // G53: the target is a machine position, whatever G54 the parameter file keeps.
  JogProgram p;
  p.length = std::abs(*target - now[a]);
  p.program = {"jog", {}, fmt::format("G21 G90 G17 G54 G49 G64\nG53 G1 {}{:.9f} F{:.9f}\nM2\n", axis, *target,
                                      speed * 60.0)};
  return p;
}

// A robot joint by "A1".."A6" or its name.
int robot_joint(const kinematics::Kinematics& k, const std::string& axis) {
  const std::string u = upper(axis);
  if (u.size() == 2 && u[0] == 'A' && u[1] >= '1' && u[1] < char('1' + k.joint_count())) return u[1] - '1';
  for (int j = 0; j < k.joint_count(); ++j)
    if (k.joints()[std::size_t(j)].name == axis) return j;
  return -1;
}

std::string axis_aggregate(const kinematics::Kinematics& k, const kinematics::JointVector& q) {
  std::string out;
  for (int j = 0; j < k.joint_count(); ++j)
    out += fmt::format("{}A{} {:.9f}", j ? ", " : "", j + 1, kinematics::to_user_units(k.joints()[std::size_t(j)], q[j]));
  return "{" + out + "}";
}

// A joint turns r times as fast as the tool (r grows without bound towards a singularity): the turn's
// acceleration is lowered to what every joint has, with room for r growing along the turn (the
// planner checks the whole turn); under a tenth of the machine's it is refused: near a singularity.
struct TurnAcceleration {
  double rad_s2 = 0.0;
  std::string error;
};

TurnAcceleration turn_acceleration(const machine::MachineFile& machine, const kinematics::JointVector& q,
                                   const Eigen::Vector3d& axis_base, const std::string& axis) {
  constexpr double room = 0.5, least_share = 0.1;
  const kinematics::Kinematics& k = *machine.kinematics.kinematics;
  kinematics::Twist unit_turn;
  unit_turn << 0, 0, 0, axis_base;  // the tool point stays; 1 rad/s about the axis
  kinematics::JointVector rates(k.joint_count());
  if (!kinematics::joint_rates(k, q, unit_turn, rates).ok)
    return {0.0, fmt::format("jog {}: the robot stands in a singularity: the tool cannot turn about that axis here; "
                             "move a joint first (on a 6R wrist, A5 away from 0)", axis)};
  const double machine_alpha = machine.limits.max_orientation_accel_rad_s2;
  double alpha = machine_alpha;
  int binding = -1;
  for (int i = 0; i < k.joint_count(); ++i) {
    const double a = room * k.joints()[std::size_t(i)].max_accel / std::abs(rates[i]);
    if (a < alpha) alpha = a, binding = i;
  }
  if (binding >= 0 && std::isfinite(machine_alpha) && alpha < least_share * machine_alpha) {
    const kinematics::JointLimit& j = k.joints()[std::size_t(binding)];
    const double per_deg = kinematics::to_user_units(j, std::abs(rates[binding])) * M_PI / 180.0;
    return {0.0, fmt::format("jog {}: near a singularity: joint '{}' turns {:.2f} {} per deg of the tool's turn here, "
                             "so the turn could accelerate at {:.1f} deg/s^2 at most (the machine's {:g}): move a "
                             "joint away first (on a 6R wrist, A5 away from 0)",
                             axis, j.name, per_deg, kinematics::user_unit(j), alpha * 180.0 / M_PI,
                             machine_alpha * 180.0 / M_PI)};
  }
  return {alpha, {}};
}

JogProgram robot_turn(const JogCommand& jog, const machine::MachineFile& machine, const kinematics::JointVector& q,
                      const std::string& axis) {
  const double speed = std::abs(jog.speed);
  const double vmax = machine.limits.max_orientation_rad_s * 180.0 / M_PI;
  if (speed > vmax + 1e-9)
    return refuse(fmt::format("jog {}: speed {:.3f} deg/s is above the tool's orientation speed {:.3f} deg/s ([path] "
                              "max_orientation_deg_s)", axis, speed, vmax));
  if (jog.distance && std::abs(*jog.distance) > max_jog_turn_deg)
    return refuse(fmt::format("jog {} by {:.3f} deg: one jog turns the tool at most {:g} deg (a turn takes the shorter "
                              "way round): jog again", axis, *jog.distance, max_jog_turn_deg));
  const kinematics::Kinematics& k = *machine.kinematics.kinematics;
  Eigen::Vector3d w = Eigen::Vector3d::Unit(axis == "A" ? 2 : axis == "B" ? 1 : 0);
  if (jog.frame == JogCommand::Frame::tool) w = k.forward(q).linear() * w;
  const TurnAcceleration accel = turn_acceleration(machine, q, w, axis);
  if (!accel.error.empty()) return refuse(accel.error);
  JogProgram p;
  p.turn_accel_deg_s2 = accel.rad_s2 * 180.0 / M_PI;
  p.cartesian_robot = true;
  p.turn = true;
  p.direction = (jog.distance ? (*jog.distance > 0 ? 1.0 : -1.0) : (jog.speed > 0 ? 1.0 : -1.0)) * w;
  p.length = jog.distance ? std::abs(*jog.distance) : 0.0;
  if (jog.distance) p.program = robot_turn_program(machine, q, p.direction, p.length, speed, p.turn_accel_deg_s2);
  return p;
}

JogProgram robot_jog(const JogCommand& jog, const machine::MachineFile& machine, const kinematics::JointVector& q) {
  const kinematics::Kinematics& k = *machine.kinematics.kinematics;
  const std::string axis = upper(jog.axis);
  if (axis == "A" || axis == "B" || axis == "C") return robot_turn(jog, machine, q, axis);
  if (axis == "X" || axis == "Y" || axis == "Z") {
    const Eigen::Isometry3d pose = k.forward(q);
    Eigen::Vector3d d = Eigen::Vector3d::Unit(axis[0] - 'X');
    if (jog.frame == JogCommand::Frame::tool) d = pose.linear() * d;
    const double speed = std::abs(jog.speed);
    if (speed > machine.limits.max_feed_mm_s + 1e-9)
      return refuse(fmt::format("jog {}: speed {:.3f} mm/s is above the path's {:.3f} mm/s", axis, speed,
                                machine.limits.max_feed_mm_s));
    JogProgram p;
    p.cartesian_robot = true;
    p.direction = (jog.distance ? (*jog.distance > 0 ? 1.0 : -1.0) : (jog.speed > 0 ? 1.0 : -1.0)) * d;
    p.length = jog.distance ? std::abs(*jog.distance) : 0.0;
    if (jog.distance) p.program = robot_line_program(machine, q, p.direction, p.length, speed);
    return p;
  }
  const int j = robot_joint(k, jog.axis);
  if (j < 0) {
    std::string names;
    for (const auto& limit : k.joints()) names += (names.empty() ? "" : ", ") + limit.name;
    return refuse(fmt::format("jog: unknown axis '{}' (this robot has X, Y, Z, A, B, C and the joints A1..A{}: {})", jog.axis,
                              k.joint_count(), names));
  }
  if (jog.frame_given) return refuse("jog: a joint jog takes no frame (base and tool are for X, Y, Z, A, B, C)");
  const kinematics::JointLimit& limit = k.joints()[std::size_t(j)];
  const double vmax = kinematics::to_user_units(limit, limit.max_velocity);
  const double speed = std::abs(jog.speed);
  if (speed > vmax + 1e-9)
    return refuse(fmt::format("jog {}: speed {:.3f} deg/s is above the joint's {:.3f} deg/s", limit.name, speed, vmax));
  const machine::SoftLimit soft = machine.soft_limits.of(std::size_t(j), k);
  std::string error;
  const auto target = target_in(jog, kinematics::to_user_units(limit, q[j]), kinematics::to_user_units(limit, soft.min),
                                kinematics::to_user_units(limit, soft.max), fmt::format("joint '{}'", limit.name), "deg", error);
  if (!target) return refuse(error);
  kinematics::JointVector goal = q;
  goal[j] = kinematics::from_user_units(limit, *target);
  JogProgram p;
  p.length = std::abs(*target - kinematics::to_user_units(limit, q[j]));
  p.program = {"jog.src", {}, fmt::format("DEF jog()\n$VEL_AXIS[{}] = {:.9f}\nPTP {}\nEND\n", j + 1,
                                          std::min(100.0, 100.0 * speed / vmax), axis_aggregate(k, goal))};
  return p;
}

}  // namespace

ProgramText robot_line_program(const machine::MachineFile& machine, const kinematics::JointVector& q,
                               const Eigen::Vector3d& direction, double length, double speed_mm_s) {
  const Eigen::Isometry3d pose = machine.kinematics.kinematics->forward(q);
  const Eigen::Vector3d p = pose.translation() + length * direction;
  // KRL's orientation is KUKA's tool frame, X along the tool: the kinematics' tool Z (RobotPath.hpp).
  const Eigen::Matrix3d kuka = pose.linear() * Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Vector3d abc = interp::krl::abc_deg_of(kuka);
  return {"jog.src", {}, fmt::format("DEF jog()\n$VEL.CP = {:.9f}\nLIN {{X {:.9f}, Y {:.9f}, Z {:.9f}, A {:.9f}, "
                                     "B {:.9f}, C {:.9f}}}\nEND\n",
                                     speed_mm_s / 1000.0, p.x(), p.y(), p.z(), abc.x(), abc.y(), abc.z())};
}

ProgramText robot_turn_program(const machine::MachineFile& machine, const kinematics::JointVector& q,
                               const Eigen::Vector3d& axis, double angle_deg, double speed_deg_s, double accel_deg_s2) {
  const Eigen::Isometry3d pose = machine.kinematics.kinematics->forward(q);
  const Eigen::Vector3d p = pose.translation();
  const Eigen::Matrix3d turned = Eigen::AngleAxisd(angle_deg * M_PI / 180.0, axis.normalized()).toRotationMatrix() * pose.linear();
  const Eigen::Vector3d abc =
      interp::krl::abc_deg_of(turned * Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix());
  // $VEL.CP only because a LIN needs one: the tool point stays.
  std::string accel;
  if (std::isfinite(accel_deg_s2)) accel = fmt::format("$ACC.ORI1 = {0:.9f}\n$ACC.ORI2 = {0:.9f}\n", accel_deg_s2);
  return {"jog.src", {}, fmt::format("DEF jog()\n$VEL.CP = {:.9f}\n$VEL.ORI1 = {:.9f}\n$VEL.ORI2 = {:.9f}\n{}"
                                     "LIN {{X {:.9f}, Y {:.9f}, Z {:.9f}, A {:.9f}, B {:.9f}, C {:.9f}}}\nEND\n",
                                     machine.limits.max_feed_mm_s / 1000.0, speed_deg_s, speed_deg_s, accel, p.x(),
                                     p.y(), p.z(), abc.x(), abc.y(), abc.z())};
}

JogProgram jog_program(const JogCommand& jog, const machine::MachineFile& machine, const kinematics::JointVector& q) {
  if (const auto* g = dynamic_cast<const kinematics::GantryXyz*>(machine.kinematics.kinematics.get()))
    return gantry_jog(jog, machine, *g, q);
  return robot_jog(jog, machine, q);
}

}  // namespace nurbsd::daemon
