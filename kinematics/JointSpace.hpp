#pragma once
// Joint-space value types shared by every machine kind. Fixed capacity so the real-time path
// never allocates: a JointVector of n <= kMaxJoints entries lives on the stack.
#include <Eigen/Core>
#include <cmath>
#include <string>

namespace nurbsd::kinematics {

inline constexpr int kMaxJoints = 8;

// Joint values: rad for revolute joints, mm for linear axes.
using JointVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxJoints, 1>;
// Rows: linear velocity (mm/s) then angular velocity (rad/s) of the tool point, in the base frame,
// per unit joint velocity; columns: joints.
using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, kMaxJoints>;

enum class JointType { revolute, linear };

// One joint's limits, in the joint's units (rad or mm; per s, per s^2).
struct JointLimit {
  std::string name;
  JointType type = JointType::revolute;
  double min = -INFINITY;
  double max = INFINITY;
  double max_velocity = INFINITY;
  double max_accel = INFINITY;
  double max_jerk = INFINITY;  // optional in machine files

  bool contains(double q) const { return q >= min && q <= max; }
};

// Degrees for revolute joints, mm for linear ones: the units of machine files and logs.
inline double to_user_units(const JointLimit& j, double value) {
  return j.type == JointType::revolute ? value * 180.0 / M_PI : value;
}
inline double from_user_units(const JointLimit& j, double value) {
  return j.type == JointType::revolute ? value * M_PI / 180.0 : value;
}
inline const char* user_unit(const JointLimit& j) { return j.type == JointType::revolute ? "deg" : "mm"; }

}  // namespace nurbsd::kinematics
