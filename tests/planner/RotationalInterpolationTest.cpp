#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "planner/geometry/CircularArc.hpp"
#include "planner/geometry/Line.hpp"
#include "planner/orientation/RotationalInterpolation.hpp"
#include "planner/orientation/ScrewOrientation.hpp"
#include "planner/orientation/TangentOrientation.hpp"
#include "planner/orientation/ZAxisOrientation.hpp"

namespace nurbsd::planner {
namespace {

constexpr double pi = std::numbers::pi;

Eigen::Quaterniond rpy(double roll, double pitch, double yaw) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
}

double angle_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) { return a.angularDistance(b); }

// |omega| per mm by central differences along a curve whose parameter is proportional to arc length.
double differenced_rate(const RotationalInterpolation& r, const Curve& c, double s, double length) {
  const double h = 1e-5;
  const auto at = [&](double f) {
    return r.orientation(f, c.derivatives(c.u_begin() + f * (c.u_end() - c.u_begin())));
  };
  return angle_between(at(s + h), at(s - h)) / (2 * h * length);
}

const Line kLine({0, 0, 0}, {300, 400, 0});  // L = 500

RotationalInterpolationInput input(OrientationMode mode, Eigen::Quaterniond start, Eigen::Quaterniond target,
                                   double length) {
  RotationalInterpolationInput in;
  in.mode = mode;
  in.start = start;
  in.target = target;
  in.path_length_mm = length;
  return in;
}

TEST(RotationalInterpolation, FixedOrientKeepsTheStartAndHasNoRate) {
  const auto start = rpy(0.3, -0.2, 1.0);
  const auto r = make_rotational_interpolation(input(OrientationMode::fixed_orient, start, rpy(1, 1, 1), 500), kLine);
  for (double s : {0.0, 0.4, 1.0}) {
    EXPECT_LT(angle_between(r->orientation(s, {}), start), 1e-15);
    EXPECT_EQ(r->angular_rate(s, {}), 0.0);
  }
}

TEST(RotationalInterpolation, FullPoseTurnsAboutOneAxisWithAngleLinearInPathLength) {
  // Start: tool down (pi about X). Target: a further 90 degrees about world Z: axis Z, angle pi/2.
  const Eigen::Quaterniond start(Eigen::AngleAxisd(pi, Eigen::Vector3d::UnitX()));
  const Eigen::Quaterniond target = Eigen::Quaterniond(Eigen::AngleAxisd(pi / 2, Eigen::Vector3d::UnitZ())) * start;
  const auto r = make_rotational_interpolation(input(OrientationMode::full_pose, start, target, 500), kLine);
  for (int i = 0; i <= 10; ++i) {
    const double s = i / 10.0;
    const Eigen::Quaterniond expected =
        Eigen::Quaterniond(Eigen::AngleAxisd(pi / 2 * s, Eigen::Vector3d::UnitZ())) * start;
    EXPECT_LT(angle_between(r->orientation(s, {}), expected), 1e-12) << s;
    EXPECT_NEAR(angle_between(r->orientation(s, {}), start), pi / 2 * s, 1e-12) << "theta_i = theta l / L";
    EXPECT_NEAR(r->angular_rate(s, {}), pi / 2 / 500, 1e-15);
  }
}

TEST(RotationalInterpolation, FullPoseTakesTheShorterWayRound) {
  const Eigen::Quaterniond start = rpy(0, 0, 0.1);
  const Eigen::Quaterniond target = rpy(0, 0, 2 * pi - 0.1);  // -0.2 rad away, not +6.08
  const ScrewOrientation r(start, target, 10);
  EXPECT_NEAR(r.angle(), 0.2, 1e-12);
  EXPECT_LT(angle_between(r.orientation(1, {}), target), 1e-12);
  EXPECT_NEAR(r.angular_rate(0.5, {}), differenced_rate(r, kLine, 0.5, 10), 1e-7);
}

TEST(RotationalInterpolation, ZPoseTiltsZOntoTheTargetZAndSpinsInProportion) {
  // Start: identity. Target: Z tilted by 60 degrees about world X, then spun 50 degrees about its Z.
  const double alpha = pi / 3, beta = 50 * pi / 180;
  const Eigen::Quaterniond start = Eigen::Quaterniond::Identity();
  const Eigen::Quaterniond target = Eigen::Quaterniond(Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX())) *
                                    Eigen::Quaterniond(Eigen::AngleAxisd(beta, Eigen::Vector3d::UnitZ()));
  const ZAxisOrientation r(start, target, 500, true);
  EXPECT_NEAR(r.tilt_angle(), alpha, 1e-12);
  EXPECT_NEAR(r.spin_angle(), beta, 1e-12);
  EXPECT_LT((r.tilt_axis() - Eigen::Vector3d::UnitX()).norm(), 1e-12) << "normal of the two Z axes";
  for (int i = 0; i <= 10; ++i) {
    const double s = i / 10.0;
    const Eigen::Quaterniond q = r.orientation(s, {});
    // Z lies in the YZ plane at angle alpha * s from +Z; X is the tilted X spun by beta * s.
    const Eigen::Vector3d z_expected(0, -std::sin(alpha * s), std::cos(alpha * s));
    EXPECT_LT((q * Eigen::Vector3d::UnitZ() - z_expected).norm(), 1e-12) << s;
    const Eigen::Vector3d x_tilted = Eigen::Vector3d::UnitX();  // the tilt about X leaves X
    const Eigen::Vector3d y_tilted = z_expected.cross(x_tilted);
    const Eigen::Vector3d x_expected = std::cos(beta * s) * x_tilted + std::sin(beta * s) * y_tilted;
    EXPECT_LT((q * Eigen::Vector3d::UnitX() - x_expected).norm(), 1e-12) << s;
    EXPECT_NEAR(r.angular_rate(s, {}), std::hypot(alpha, beta) / 500, 1e-15);
    if (s > 0 && s < 1) {
      EXPECT_NEAR(r.angular_rate(s, {}), differenced_rate(r, kLine, s, 500), 1e-7);
    }
  }
  EXPECT_LT(angle_between(r.orientation(1, {}), target), 1e-12) << "Z_POSE reaches the target pose";
}

TEST(RotationalInterpolation, ZPoseNoSpinReachesTheTargetZOnly) {
  const double alpha = pi / 3, beta = 50 * pi / 180;
  const Eigen::Quaterniond target = Eigen::Quaterniond(Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX())) *
                                    Eigen::Quaterniond(Eigen::AngleAxisd(beta, Eigen::Vector3d::UnitZ()));
  const auto r = make_rotational_interpolation(
      input(OrientationMode::z_pose_no_spin, Eigen::Quaterniond::Identity(), target, 500), kLine);
  const Eigen::Quaterniond end = r->orientation(1, {});
  EXPECT_LT((end * Eigen::Vector3d::UnitZ() - target * Eigen::Vector3d::UnitZ()).norm(), 1e-12);
  EXPECT_LT((end * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitX()).norm(), 1e-12) << "no spin";
  EXPECT_NEAR(r->angular_rate(0.5, {}), alpha / 500, 1e-15);
}

TEST(RotationalInterpolation, ZPoseWithOppositeZAxesTiltsByPi) {
  const Eigen::Quaterniond start = Eigen::Quaterniond::Identity();
  const Eigen::Quaterniond target(Eigen::AngleAxisd(pi, Eigen::Vector3d::UnitY()));
  const ZAxisOrientation r(start, target, 100, true);
  EXPECT_NEAR(r.tilt_angle(), pi, 1e-12);
  EXPECT_LT(angle_between(r.orientation(1, {}), target), 1e-9);
}

TEST(RotationalInterpolation, TurnOnTheSpotIsRefused) {
  EXPECT_THROW(make_rotational_interpolation(input(OrientationMode::full_pose, rpy(0, 0, 0), rpy(0, 0, 1), 0), kLine),
               std::invalid_argument);
}

// A helix about Z (radius 50, rise 40 over 1.5 turns): parameter proportional to arc length.
const double kSweep = 3 * pi, kRadius = 50, kRise = 40;
const CircularArc kHelix({kRadius, 0, 0}, {-kRadius, 0, kRise}, {0, 0, 0}, {0, 0, 1}, ArcDirection::counter_clockwise, 1);
const double kHelixLength = std::hypot(kRadius * kSweep, kRise);

TEST(RotationalInterpolation, XTangentPoseKeepsToolXOnTheTangentAndZOnTheSurfaceNormal) {
  // Surface: the cylinder's outward normal is not fixed; use the plane normal Z (the helix climbs
  // slowly, so the tangent is never parallel to Z). Start rolled 0, target rolled 30 degrees.
  const double roll_end = pi / 6;
  RotationalInterpolationInput in;
  in.mode = OrientationMode::x_tangent_pose;
  in.path_length_mm = kHelixLength;
  in.reference = {TangentReference::Kind::surface_normal, Eigen::Vector3d::UnitZ()};
  const auto t0 = kHelix.derivatives(0).d1.normalized();
  const auto t1 = kHelix.derivatives(1).d1.normalized();
  const auto frame_at = [](const Eigen::Vector3d& t, double roll) {
    const Eigen::Vector3d z = (Eigen::Vector3d::UnitZ() - t.z() * t).normalized();
    Eigen::Matrix3d f;
    f << t, z.cross(t), z;
    return Eigen::Quaterniond(f * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()).toRotationMatrix());
  };
  in.start = frame_at(t0, 0.0);
  in.target = frame_at(t1, roll_end);
  const auto r = make_rotational_interpolation(in, kHelix);
  double worst_x = 0;
  for (int i = 0; i <= 1000; ++i) {
    const double s = i / 1000.0;
    const CurveDerivatives d = kHelix.derivatives(s);
    const Eigen::Quaterniond q = r->orientation(s, d);
    const Eigen::Vector3d tangent = d.d1.normalized();
    worst_x = std::max(worst_x, (q * Eigen::Vector3d::UnitX() - tangent).norm());
    // Roll about X from the surface-normal frame, linear in path length.
    const Eigen::Vector3d z_ref = (Eigen::Vector3d::UnitZ() - tangent.z() * tangent).normalized();
    const Eigen::Vector3d z = q * Eigen::Vector3d::UnitZ();
    const double roll = std::atan2(z.dot(tangent.cross(z_ref)), z.dot(z_ref));
    EXPECT_NEAR(roll, roll_end * s, 1e-12) << s;
    if (i % 100 == 50) {
      EXPECT_NEAR(r->angular_rate(s, d), differenced_rate(*r, kHelix, s, kHelixLength), 1e-8);
    }
  }
  EXPECT_LT(worst_x, 1e-9) << "tool X on the path tangent";
  EXPECT_LT(angle_between(r->orientation(1, kHelix.derivatives(1)), in.target), 1e-12);
}

TEST(RotationalInterpolation, XTangentPoseOnTheBinormalTurnsWithTheDarbouxVector) {
  // With Z on the binormal the frame is Frenet's; its angular rate per arc length is the Darboux
  // vector tau T + k B, |.| = sqrt(k^2 + tau^2) = 1 / sqrt(r^2 + c^2) for a helix.
  RotationalInterpolationInput in;
  in.mode = OrientationMode::x_tangent_pose;
  in.path_length_mm = kHelixLength;
  in.reference.kind = TangentReference::Kind::binormal;
  const auto r = make_rotational_interpolation(in, kHelix);  // start = target = identity: roll 0 to 0
  const double c = kRise / kSweep;
  for (double s : {0.1, 0.5, 0.9}) {
    const CurveDerivatives d = kHelix.derivatives(s);
    EXPECT_NEAR(r->angular_rate(s, d), 1 / std::hypot(kRadius, c), 1e-12);
    const Eigen::Vector3d b = d.d1.cross(d.d2).normalized();
    const Eigen::Quaterniond q = r->orientation(s, d);
    const auto& t = dynamic_cast<const TangentOrientation&>(*r);
    const Eigen::Vector3d z_expected =
        Eigen::AngleAxisd(t.start_roll() + t.roll_change() * s, d.d1.normalized()).inverse() * b;
    EXPECT_LT((q * Eigen::Vector3d::UnitZ() - z_expected).norm(), 1e-12);
  }
}

TEST(RotationalInterpolation, XTangentPoseRefusesATangentAlongTheSurfaceNormal) {
  RotationalInterpolationInput in;
  in.mode = OrientationMode::x_tangent_pose;
  in.path_length_mm = 10;
  in.reference = {TangentReference::Kind::surface_normal, Eigen::Vector3d::UnitZ()};
  EXPECT_THROW(make_rotational_interpolation(in, Line({0, 0, 0}, {0, 0, 10})), std::invalid_argument);
}

}  // namespace
}  // namespace nurbsd::planner
