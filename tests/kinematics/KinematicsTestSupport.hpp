#pragma once
// What the kinematics tests share: the machine files, random joint values inside the limits, and
// the distance between two poses.
#include <Eigen/Geometry>
#include <random>
#include <string>

#include "kinematics/DampedLeastSquaresIk.hpp"
#include "kinematics/OpwKinematics.hpp"

namespace nurbsd::kinematics::test {

inline std::string machine_path(const std::string& file) { return std::string(NURBSD_SOURCE_DIR) + "/machines/" + file; }

inline SerialChain kr6_chain() { return SerialChain::from_urdf_file(machine_path("kr6r900.urdf"), "base_link", "tool0"); }
inline SerialChain ur5_chain() { return SerialChain::from_urdf_file(machine_path("ur5.urdf"), "world", "tool0"); }

inline const OpwKinematics& kr6() {
  static const OpwKinematics k(kr6_chain());
  return k;
}
inline const DampedLeastSquaresIk& ur5() {
  static const DampedLeastSquaresIk k(ur5_chain());
  return k;
}

constexpr double kMetre = 1000.0;  // mm: tolerances are stated in m

inline JointVector joints6(double a1, double a2, double a3, double a4, double a5, double a6) {
  JointVector q(6);
  q << a1, a2, a3, a4, a5, a6;
  return q;
}

// Uniform inside each joint's travel (revolute ranges wider than one turn folded to +-pi).
inline JointVector random_joints(const Kinematics& kin, std::mt19937_64& rng, double margin = 0.0) {
  JointVector q(kin.joint_count());
  for (int i = 0; i < kin.joint_count(); ++i) {
    const JointLimit& j = kin.joints()[i];
    const double lo = std::max(j.min, -M_PI) + margin, hi = std::min(j.max, M_PI) - margin;
    q[i] = std::uniform_real_distribution<double>(lo, hi)(rng);
  }
  return q;
}

inline double position_error(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.translation() - b.translation()).norm();
}
inline double orientation_error(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear() * b.linear().transpose()).angle();
}

}  // namespace nurbsd::kinematics::test
