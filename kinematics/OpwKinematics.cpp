#include "kinematics/OpwKinematics.hpp"

#include <cmath>

namespace nurbsd::kinematics {
namespace {

constexpr double kTwoPi = 2.0 * M_PI;
constexpr double kReachSlack = 1e-12;  // relative: rounding at the workspace boundary

// Rotation about y in the arm plane's (x, z) coordinates, as the joints 2 and 3 turn it.
Eigen::Vector2d rotate_y(const Eigen::Vector2d& v, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * v.x() + s * v.y(), -s * v.x() + c * v.y()};
}

double angle_of(const Eigen::Vector2d& v) { return std::atan2(v.y(), v.x()); }

double wrap(double q) { return std::remainder(q, kTwoPi); }

double unwrap_to(double q, double seed) { return q + kTwoPi * std::round((seed - q) / kTwoPi); }

}  // namespace

OpwKinematics::OpwKinematics(SerialChain chain) : SerialRobot(std::move(chain)), geometry_(derive_opw_geometry(chain_)) {}

void OpwKinematics::solve_all(const Eigen::Isometry3d& pose, const JointVector& seed, OpwSolutions& out) const {
  const OpwGeometry& g = geometry_;
  const auto& s = g.parameters.signs;
  out.valid.fill(false);

  const Eigen::Vector3d wrist = pose * g.wrist_in_tool - g.origin;
  const double r2 = wrist.x() * wrist.x() + wrist.y() * wrist.y();
  const double b = g.parameters.b;
  if (r2 < b * b * (1.0 - kReachSlack)) return;
  const double reach = std::sqrt(std::max(r2 - b * b, 0.0));
  // On joint 1's axis (b = 0) the heading is free: keep the seed's.
  const bool on_axis = std::sqrt(r2) < 1e-9 && std::abs(b) < 1e-9;

  const Eigen::Vector2d upper = g.j3 - g.j2;
  const Eigen::Vector2d fore = g.wrist - g.j3;
  const double l2 = upper.norm(), l3 = fore.norm();
  const double elbow_zero = angle_of(fore) - angle_of(upper);  // forearm vs upper arm at q3 = 0
  // Wrist rotation target in zero-configuration terms; axes 2 and 3 are parallel, so their
  // rotations add up to one about axis 2.
  const Eigen::Matrix3d target = pose.linear() * g.tool_rotation_zero.transpose();
  const double axis3_along_2 = g.axes[2].dot(g.axes[1]);
  // Wrist axes at q = 0: J4 along u, J5 along v (perpendicular), J6 along +-u.
  const Eigen::Vector3d& u = g.axes[3];
  const Eigen::Vector3d& v = g.axes[4];
  const Eigen::Vector3d e = v.cross(u);
  const double s6 = g.axes[5].dot(u) > 0.0 ? 1.0 : -1.0;

  for (int shoulder = 0; shoulder < 2; ++shoulder) {
    const double x = shoulder == 0 ? reach : -reach;
    const double psi = on_axis ? s[0] * seed[0] + g.heading
                               : std::atan2(wrist.y(), wrist.x()) - std::atan2(b, x);
    const double q1 = s[0] * (psi - g.heading);
    const Eigen::Matrix3d r1_target = Eigen::AngleAxisd(q1, g.axes[0]).toRotationMatrix().transpose() * target;

    const Eigen::Vector2d d = Eigen::Vector2d(x, wrist.z()) - g.j2;
    double k = (d.squaredNorm() - l2 * l2 - l3 * l3) / (2.0 * l2 * l3);
    if (std::abs(k) > 1.0 + kReachSlack) continue;
    k = std::clamp(k, -1.0, 1.0);
    const double bend_abs = std::acos(k);
    for (int elbow = 0; elbow < 2; ++elbow) {
      const double bend = elbow == 0 ? bend_abs : -bend_abs;
      const double theta3 = elbow_zero - bend;
      const Eigen::Vector2d arm = upper + rotate_y(fore, theta3);
      const double theta2 = angle_of(arm) - angle_of(d);
      const double q2 = s[1] * theta2, q3 = s[2] * theta3;

      // Wrist: rotation left for joints 4..6, in the zero-configuration axes.
      const Eigen::Matrix3d w =
          Eigen::AngleAxisd(q2 + axis3_along_2 * q3, g.axes[1]).toRotationMatrix().transpose() * r1_target;
      const Eigen::Vector3d wu = w * u;
      const double cos5 = u.dot(wu);
      const double sin5_abs = std::hypot(wu.dot(e), wu.dot(v));

      double q4, q5;
      if (sin5_abs > kWristSingular) {
        q4 = std::atan2(wu.dot(v), wu.dot(e));
        q5 = std::atan2(sin5_abs, cos5);
      } else {
        q4 = seed[3];
        q5 = cos5 > 0.0 ? 0.0 : M_PI;
      }
      // J6 from what J4 and J5 leave, so rounding in J4 near the singularity cannot tilt the tool.
      const Eigen::Matrix3d rest =
          (Eigen::AngleAxisd(q4, u) * Eigen::AngleAxisd(q5, v)).toRotationMatrix().transpose() * w;
      const Eigen::Vector3d vee(rest(2, 1) - rest(1, 2), rest(0, 2) - rest(2, 0), rest(1, 0) - rest(0, 1));
      const double q6 = s6 * std::atan2(0.5 * vee.dot(u), 0.5 * (rest.trace() - 1.0));

      const int index = 4 * shoulder + 2 * elbow;
      out.q[index] = {q1, q2, q3, q4, q5, q6};
      // The flipped wrist (J4 + pi, -J5, J6 + pi) gives the same rotation; at the singularity
      // there is no second wrist.
      out.q[index + 1] = sin5_abs > kWristSingular
                             ? std::array<double, 6>{q1, q2, q3, wrap(q4 + M_PI), -q5, wrap(q6 + M_PI)}
                             : out.q[index];
      out.valid[index] = out.valid[index + 1] = true;
    }
  }
}

IkResult OpwKinematics::inverse(const Eigen::Isometry3d& pose, const JointVector& seed, JointVector& q) const {
  OpwSolutions all;
  solve_all(pose, seed, all);
  int best = -1;
  double best_distance = INFINITY;
  for (int i = 0; i < 8; ++i) {
    if (!all.valid[i]) continue;
    double distance = 0.0;
    for (int j = 0; j < 6; ++j) {
      double& a = all.q[i][j];
      a = unwrap_to(a, seed[j]);
      distance += (a - seed[j]) * (a - seed[j]);
    }
    if (distance < best_distance) {
      best_distance = distance;
      best = i;
    }
  }
  if (best < 0) return {IkStatus::unreachable};
  q.resize(6);
  for (int j = 0; j < 6; ++j) q[j] = all.q[best][j];
  // The continuous branch is the answer; jumping to another to dodge a limit would flip the arm.
  if (const int j = first_joint_outside_travel(q); j >= 0) return {IkStatus::joint_limit, j, q[j]};
  return {};
}

}  // namespace nurbsd::kinematics
