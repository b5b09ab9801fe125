#include "kinematics/OpwGeometry.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace nurbsd::kinematics {
namespace {

constexpr double kAngleTol = 1e-9;  // rad: parallel / perpendicular
constexpr double kLengthTol = 1e-6;  // mm: axes meeting

int sign_of(double v) { return v < 0.0 ? -1 : 1; }

bool parallel(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return a.cross(b).norm() < kAngleTol; }
bool perpendicular(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return std::abs(a.dot(b)) < kAngleTol; }

// Closest point on line (p, d) to line (q, e), and the lines' distance; d, e unit, not parallel.
Eigen::Vector3d meeting_point(const Eigen::Vector3d& p, const Eigen::Vector3d& d, const Eigen::Vector3d& q,
                              const Eigen::Vector3d& e, double& distance) {
  const Eigen::Vector3d n = d.cross(e);
  distance = std::abs((q - p).dot(n)) / n.norm();
  const double t = (q - p).cross(e).dot(n) / n.squaredNorm();
  return p + t * d;
}

double line_point_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& d, const Eigen::Vector3d& x) {
  return (x - p).cross(d).norm();
}

}  // namespace

OpwGeometry derive_opw_geometry(const SerialChain& chain) {
  if (chain.size() != 6)
    throw std::invalid_argument("OPW inverse kinematics needs 6 revolute joints, the chain has " +
                                std::to_string(chain.size()));
  const auto& joints = chain.joints();
  auto fail = [&](int i, const std::string& why) {
    throw std::invalid_argument("joint '" + joints[i].limit.name + "' does not fit the OPW form (ortho-parallel "
                                "base, spherical wrist): " + why);
  };

  OpwGeometry g;
  std::array<Eigen::Vector3d, 6> point;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 6; ++i) {
    t = t * joints[i].origin;
    g.axes[i] = t.linear() * joints[i].axis;
    point[i] = t.translation();
  }
  const Eigen::Isometry3d tool_zero = t * chain.tip();
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();

  if (!parallel(g.axes[0], z)) fail(0, "its axis is not the base z axis");
  if (!perpendicular(g.axes[1], z)) fail(1, "its axis is not perpendicular to joint 1's");
  if (!parallel(g.axes[2], g.axes[1])) fail(2, "its axis is not parallel to joint 2's");
  if (!perpendicular(g.axes[4], g.axes[3])) fail(4, "its axis is not perpendicular to joint 4's");
  double gap = 0.0;
  const Eigen::Vector3d wrist = meeting_point(point[3], g.axes[3], point[4], g.axes[4], gap);
  if (gap > kLengthTol) fail(4, "its axis does not meet joint 4's (no spherical wrist)");
  if (!parallel(g.axes[5], g.axes[3])) fail(5, "its axis is not parallel to joint 4's at the zero position");
  if (line_point_distance(point[5], g.axes[5], wrist) > kLengthTol)
    fail(5, "its axis does not pass through the wrist centre of joints 4 and 5");

  g.origin = point[0] - point[0].dot(z) * z;
  g.x_axis = g.axes[1].cross(z).normalized();
  if ((wrist - g.origin).dot(g.x_axis) < 0.0) g.x_axis = -g.x_axis;
  g.y_axis = z.cross(g.x_axis);
  g.heading = std::atan2(g.x_axis.y(), g.x_axis.x());
  auto in_plane = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d r = p - g.origin;
    return Eigen::Vector2d(r.dot(g.x_axis), r.dot(z));
  };
  g.j2 = in_plane(point[1]);
  g.j3 = in_plane(point[2]);
  g.wrist = in_plane(wrist);
  g.tool_rotation_zero = tool_zero.linear();
  g.wrist_in_tool = tool_zero.inverse() * wrist;

  OpwParameters& p = g.parameters;
  const Eigen::Vector2d upper = g.j3 - g.j2;
  const Eigen::Vector2d fore = g.wrist - g.j3;
  if (upper.norm() < kLengthTol) fail(2, "its axis coincides with joint 2's");
  const Eigen::Vector2d u = upper.normalized();
  p.a1 = g.j2.x();
  p.c1 = g.j2.y();
  p.c2 = upper.norm();
  p.c3 = fore.dot(u);
  p.a2 = -(u.x() * fore.y() - u.y() * fore.x());
  p.b = (wrist - g.origin).dot(g.y_axis);
  const Eigen::Vector3d forearm = g.axes[3] * sign_of(g.axes[3].dot(wrist - point[2]));
  p.c4 = (tool_zero.translation() - wrist).dot(forearm);
  p.signs = {sign_of(g.axes[0].dot(z)),       sign_of(g.axes[1].dot(g.y_axis)), sign_of(g.axes[2].dot(g.y_axis)),
             sign_of(g.axes[3].dot(forearm)), sign_of(g.axes[4].dot(g.y_axis)), sign_of(g.axes[5].dot(forearm))};
  p.offsets = {g.heading, std::atan2(upper.x(), upper.y()), 0.0, 0.0, 0.0, 0.0};
  return g;
}

}  // namespace nurbsd::kinematics
