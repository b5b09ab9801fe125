// One robot motion per cycle on the KR6 R900: curve + orientation mode + profile -> pose -> joints
// through the OPW inverse. The orientation speed measured between setpoints stays inside the limit
// that bounded the profile, and the joints stay continuous (per-cycle steps inside the URDF speeds).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tools/machine-file/MachineFile.hpp"
#include "planner/geometry/InterpolatingSpline.hpp"
#include "planner/geometry/Line.hpp"
#include "planner/limits/OrientationSpeedLimit.hpp"
#include "planner/trajectory/PoseInterpolator.hpp"
#include "planner/lookahead/TrapezoidalProfile.hpp"

namespace nurbsd::planner {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double cycle = 1e-3;
const Eigen::Vector3d kWork(500, 0, 250);  // the KR6 machine's G54
const Eigen::Quaterniond kDown(Eigen::AngleAxisd(pi, Eigen::Vector3d::UnitY()));  // tool Z pointing down

const kinematics::MachineKinematics& kr6() {
  static const kinematics::MachineKinematics m = machine::load_machine_kinematics(std::string(NURBSD_SOURCE_DIR) + "/machines/kr6r900.toml");
  return m;
}

struct RunReport {
  double worst_orientation_speed = 0;  // rad/s, from consecutive setpoints
  double worst_joint_step_ratio = 0;   // per-cycle joint step / (max_velocity * cycle)
  double worst_fk_error = 0;           // mm
  double worst_x_off_tangent = 0;
  int cycles = 0;
};

RunReport run(const Curve& curve, const RotationalInterpolationInput& in_without_length, double w_max) {
  const ArcLengthTable table(curve);
  RotationalInterpolationInput in = in_without_length;
  in.path_length_mm = table.length();
  const auto orientation = make_rotational_interpolation(in, curve);
  const double v_max = std::min(250.0, orientation_speed_limit(*orientation, table, w_max));
  TrapezoidalProfile profile;
  EXPECT_TRUE(TrapezoidalProfile::calculate({table.length(), 0, 0, {v_max, 2000.0, 0.0}}, profile).ok());
  BlockInterpolator position(table, profile, {cycle, 0.0, {}});
  PoseInterpolator poses(position, table, *orientation);

  const kinematics::Kinematics& k = *kr6().kinematics;
  kinematics::JointVector seed(6), q(6);
  seed << 0, -pi / 2, pi / 2, 0, pi / 2, 0;
  Eigen::Isometry3d first = Eigen::Isometry3d::Identity();
  first.linear() = orientation->orientation(0, curve.derivatives(curve.u_begin())).toRotationMatrix();
  first.translation() = curve.point(curve.u_begin());
  EXPECT_TRUE(k.inverse(first, seed, q));
  seed = q;
  Eigen::Quaterniond previous(first.linear());
  RunReport r;
  while (!poses.done()) {
    const PoseSetpoint p = poses.next();
    ++r.cycles;
    const kinematics::IkResult ik = k.inverse(p.pose(), seed, q);
    EXPECT_TRUE(ik) << kinematics::describe(ik, k) << " at s = " << p.path.path.s;
    if (!ik) break;
    for (int j = 0; j < 6; ++j)
      r.worst_joint_step_ratio =
          std::max(r.worst_joint_step_ratio, std::abs(q[j] - seed[j]) / (k.joints()[j].max_velocity * cycle));
    r.worst_fk_error = std::max(r.worst_fk_error, (k.forward(q).translation() - p.path.point).norm());
    r.worst_orientation_speed = std::max(r.worst_orientation_speed, p.orientation.angularDistance(previous) / cycle);
    r.worst_x_off_tangent = std::max(r.worst_x_off_tangent, (p.orientation * Eigen::Vector3d::UnitX() - p.path.tangent).norm());
    EXPECT_LE(p.angular_speed_rad_s, w_max * (1 + 1e-9));
    previous = p.orientation;
    seed = q;
  }
  return r;
}

TEST(PoseInterpolatorKr6, ZPoseLinKeepsOrientationSpeedAndJointsContinuous) {
  const Line line(kWork + Eigen::Vector3d(-50, -100, 0), kWork + Eigen::Vector3d(50, 100, 50));
  RotationalInterpolationInput in;
  in.mode = OrientationMode::z_pose;
  in.start = kDown;
  in.target = Eigen::Quaterniond(Eigen::AngleAxisd(pi / 6, Eigen::Vector3d::UnitX())) * kDown *
              Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()));
  const double w_max = 0.5;  // rad/s: binds below the 250 mm/s path speed
  const RunReport r = run(line, in, w_max);
  std::cout << "Z_POSE LIN: " << r.cycles << " cycles, orientation speed " << r.worst_orientation_speed
            << " rad/s (limit " << w_max << "), joint step/limit " << r.worst_joint_step_ratio << "\n";
  EXPECT_LE(r.worst_orientation_speed, w_max * (1 + 1e-6));
  EXPECT_GT(r.worst_orientation_speed, w_max * 0.99) << "the limit is the one that binds";
  EXPECT_LT(r.worst_joint_step_ratio, 1.0);
  EXPECT_LT(r.worst_fk_error, 1e-6);
}

TEST(PoseInterpolatorKr6, XTangentSplineKeepsToolXOnTheTangentAtEveryCycle) {
  // A SPLINE-like curve through points across the work frame (along -Y), tool Z normal to a surface
  // that faces the robot (tilted 40 degrees from straight down, towards it). Straight down in front of
  // the KR6 puts A5 within 20 degrees of the wrist singularity, where turning the tool about the
  // vertical swings A4 to its travel limit; tilted, A5 sits near 60 degrees.
  const Eigen::Vector3d normal(-std::sin(40 * pi / 180), 0, -std::cos(40 * pi / 180));
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i <= 6; ++i) pts.push_back(kWork + Eigen::Vector3d(40 * std::sin(i * 0.9), 90 - 30 * i, 10 * (i % 2)));
  const InterpolatingSpline spline = interpolate_points(pts);
  RotationalInterpolationInput in;
  in.mode = OrientationMode::x_tangent_pose;
  in.reference = {TangentReference::Kind::surface_normal, normal};
  const Eigen::Vector3d t0 = spline.curve.derivatives(0).d1.normalized();
  Eigen::Matrix3d f0;
  const Eigen::Vector3d z0 = (normal - normal.dot(t0) * t0).normalized();
  f0 << t0, z0.cross(t0), z0;
  in.start = Eigen::Quaterniond(f0);
  in.target = in.start;  // roll 0 at the end's tangent frame too
  const double w_max = 1.0;
  const RunReport r = run(spline.curve, in, w_max);
  std::cout << "X_TANGENT spline: " << r.cycles << " cycles, orientation speed " << r.worst_orientation_speed
            << " rad/s, X off tangent " << r.worst_x_off_tangent << ", joint step/limit " << r.worst_joint_step_ratio << "\n";
  EXPECT_LT(r.worst_x_off_tangent, 1e-9);
  EXPECT_LE(r.worst_orientation_speed, w_max * (1 + 1e-6)) << "sampled bound, differenced speed";
  EXPECT_LT(r.worst_joint_step_ratio, 1.0);
  EXPECT_LT(r.worst_fk_error, 1e-6);
}

}  // namespace
}  // namespace nurbsd::planner
