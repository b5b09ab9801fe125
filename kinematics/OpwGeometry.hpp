#pragma once
// The ortho-parallel-base, spherical-wrist form of Brandstötter, Angerer and Hofbaur (2014), read
// off a SerialChain at its zero configuration. Besides the paper's parameters (a1, a2, b, c1..c4,
// offsets, signs) it keeps the zero-configuration geometry the solver works on, so any URDF frame
// convention (axis signs, fixed rotations, tool frames) is taken as it is.
#include <Eigen/Geometry>
#include <array>

#include "kinematics/SerialChain.hpp"

namespace nurbsd::kinematics {

// The paper's parameters (mm, rad). Its joint angle is theta_i = sign_i * q_i + offset_i.
struct OpwParameters {
  double a1 = 0, a2 = 0, b = 0, c1 = 0, c2 = 0, c3 = 0, c4 = 0;
  std::array<double, 6> offsets{};
  std::array<int, 6> signs{};
};

struct OpwGeometry {
  OpwParameters parameters;
  // Arm plane at q = 0: x along the arm, y along joint 2's axis line, z the base z; origin on
  // joint 1's axis at base height.
  Eigen::Vector3d origin, x_axis, y_axis;
  double heading = 0;                       // angle of x_axis in the base xy plane
  Eigen::Vector2d j2, j3, wrist;            // (x, z) in the arm plane: axis 2, axis 3, wrist centre
  std::array<Eigen::Vector3d, 6> axes;      // joint axes in the base frame at q = 0
  Eigen::Matrix3d tool_rotation_zero;       // tool orientation at q = 0
  Eigen::Vector3d wrist_in_tool;            // wrist centre in the tool frame (constant)
};

// Throws std::invalid_argument naming the joint that breaks the form.
OpwGeometry derive_opw_geometry(const SerialChain& chain);

}  // namespace nurbsd::kinematics
