#include "kinematics/KukaStatusTurn.hpp"

#include <cmath>
#include <numbers>

namespace nurbsd::kinematics {

namespace {
constexpr double two_pi = 2.0 * std::numbers::pi;
}

KukaStatusTurn::KukaStatusTurn(const OpwKinematics& robot) : robot_(&robot) {
  const OpwGeometry& g = robot.geometry();
  // In the arm plane (x, z): the upper arm d from axis 2 to axis 3, the forearm r from axis 3 to the
  // wrist. A3 turns r about axis 3; phi is the turn that lays r along d.
  const Eigen::Vector2d d = g.j3 - g.j2, r = g.wrist - g.j3;
  const double about_y = std::atan2(r.y() * d.x() - r.x() * d.y(), r.dot(d));  // rotation about +y, r onto d
  const double sign3 = g.axes[2].dot(g.y_axis) > 0 ? 1.0 : -1.0;
  stretched_a3_ = about_y * sign3;
}

int KukaStatusTurn::status(const JointVector& q) const {
  const OpwGeometry& g = robot_->geometry();
  const Eigen::Vector3d wrist = robot_->forward(q) * g.wrist_in_tool;
  const Eigen::Vector3d a1_x = Eigen::AngleAxisd(q[0], g.axes[0]) * g.x_axis;
  const bool overhead = (wrist - g.origin).dot(a1_x) < 0.0;
  const bool elbow = std::remainder(q[2] - stretched_a3_, two_pi) >= 0.0;
  const bool wrist_down = std::remainder(q[4], two_pi) <= 0.0;
  return (overhead ? 1 : 0) | (elbow ? 2 : 0) | (wrist_down ? 4 : 0);
}

int KukaStatusTurn::turn(const JointVector& q) {
  int t = 0;
  for (int i = 0; i < 6; ++i)
    if (q[i] < 0.0) t |= 1 << i;
  return t;
}

IkResult KukaStatusTurn::inverse(const Eigen::Isometry3d& pose, int s, std::optional<int> t, const JointVector& seed,
                                 JointVector& q) const {
  OpwSolutions all;
  robot_->solve_all(pose, seed, all);
  const auto limits = robot_->joints();
  for (int b = 0; b < 8; ++b) {
    if (!all.valid[b]) continue;
    JointVector candidate(6);
    for (int i = 0; i < 6; ++i) candidate[i] = seed[i] + std::remainder(all.q[b][i] - seed[i], two_pi);
    if (status(candidate) != (s & 7)) continue;
    if (t) {
      // Whole turns put each joint on the side of zero its turn bit names.
      for (int i = 0; i < 6; ++i) {
        const bool negative = (*t >> i) & 1;
        double& v = candidate[i];
        v = std::remainder(v, two_pi);
        if (negative && v >= 0.0) v -= two_pi;
        if (!negative && v < 0.0) v += two_pi;
      }
    }
    for (int i = 0; i < 6; ++i)
      if (!limits[i].contains(candidate[i])) return {IkStatus::joint_limit, i, candidate[i]};
    q = candidate;
    return {};
  }
  return {IkStatus::unreachable};
}

}  // namespace nurbsd::kinematics
