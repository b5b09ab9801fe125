// The program path's pieces: speed limits per curve interval and per junction, against the
// formulas written out here; G61 stops, dwells and a repeated first control point through the
// whole trajectory.

#include <gtest/gtest.h>

#include <cmath>
#include <deque>

#include "ListSource.hpp"
#include "planner/geometry/CircularArc.hpp"
#include "planner/limits/CurveSpeedLimit.hpp"
#include "planner/limits/JunctionSpeedLimit.hpp"
#include "planner/geometry/Line.hpp"
#include "planner/geometry/Nurbs.hpp"
#include "planner/arclength/ParameterPredictor.hpp"
#include "planner/orientation/RotationalInterpolation.hpp"
#include "GantryTrajectory.hpp"
#include "planner/trajectory/Trajectory.hpp"

namespace nurbsd::planner {
namespace {

using Eigen::Vector3d;

MotionLimits gantry() { return test::gantry_limits(); }

TEST(CurveSpeedLimit, ArcInXyIsCentripetalWithWhatTheAxesLeave) {
  const CircularArc arc({10, 0, 0}, {-10, 0, 0}, {0, 0, 0}, Vector3d::UnitZ(), ArcDirection::counter_clockwise);
  const ArcLengthTable table(arc);
  const MotionLimits l = gantry();
  // Normal acceleration: min(1500, sqrt(3000^2 - 1500^2)) = 1500 mm/s^2; sqrt(1500 * 10) = 122.47 mm/s,
  // below the chord limit 2 sqrt(d (2r - d)) / T = 632 mm/s and the jerk limit cbrt(J r^2) = 171 mm/s.
  for (const SpeedLimitInterval& in : curve_speed_limits(table, l)) EXPECT_NEAR(in.v_max, std::sqrt(1500.0 * 10.0), 1e-6);
  // A tighter tolerance makes the chord limit the smallest: 2 sqrt(1e-5 (20 - 1e-5)) / 1e-3 = 28.28 mm/s.
  MotionLimits fine = l;
  fine.tolerance_mm = 1e-5;
  EXPECT_NEAR(curve_speed_limits(table, fine).front().v_max, 2 * std::sqrt(1e-5 * (20 - 1e-5)) / 1e-3, 1e-6);
}

TEST(CurveSpeedLimit, ArcInXzLeavesLessForZ) {
  // Z's 2000 mm/s^2 next to 1500 tangential leaves sqrt(2000^2 - 1500^2) = 1322.9 for the normal.
  const CircularArc arc({10, 0, 0}, {-10, 0, 0}, {0, 0, 0}, Vector3d::UnitY(), ArcDirection::clockwise);
  const ArcLengthTable table(arc);
  const double a_n = std::sqrt(2000.0 * 2000.0 - 1500.0 * 1500.0);
  for (const SpeedLimitInterval& in : curve_speed_limits(table, gantry())) EXPECT_NEAR(in.v_max, std::sqrt(a_n * 10.0), 1e-6);
}

TEST(CurveSpeedLimit, AWholeCircleInXyIsNotHeldToZsSpeed) {
  // One table interval may span the whole turn; Z's share of the tangent stays 0 all along it, so
  // Z's 150 mm/s does not bound it: the centripetal sqrt(1500 * 50) = 273.9 mm/s does.
  const CircularArc circle({50, 0, 0}, {50, 0, 0}, {0, 0, 0}, Vector3d::UnitZ(), ArcDirection::counter_clockwise);
  for (const SpeedLimitInterval& in : curve_speed_limits(ArcLengthTable(circle), gantry()))
    EXPECT_NEAR(in.v_max, std::sqrt(1500.0 * 50.0), 1e-6);
}

TEST(CurveSpeedLimit, LineIsBoundByItsAxesVelocity) {
  const Line along_z({0, 0, 0}, {0, 0, 10});
  EXPECT_DOUBLE_EQ(curve_speed_limits(ArcLengthTable(along_z), gantry()).front().v_max, 150.0);
  const Line diagonal({0, 0, 0}, {10, 0, 10});
  EXPECT_NEAR(curve_speed_limits(ArcLengthTable(diagonal), gantry()).front().v_max, 150.0 * std::sqrt(2.0), 1e-9);
}

TEST(JunctionSpeedLimit, TangentJoinsPassCornersStopKinksAreJerkBound) {
  const MotionLimits l = gantry();
  const Line in({-10, 0, 0}, {0, 0, 0});
  const CircularArc tangent({0, 0, 0}, {10, 10, 0}, {0, 10, 0}, Vector3d::UnitZ(), ArcDirection::counter_clockwise);
  EXPECT_TRUE(std::isinf(junction_speed_limit(ArcLengthTable(in), ArcLengthTable(tangent), l)));
  const Line corner({0, 0, 0}, {0, 10, 0});
  EXPECT_EQ(junction_speed_limit(ArcLengthTable(in), ArcLengthTable(corner), l), 0.0);
  // 0.01 deg: |dT| = 2 sin(theta/2); the jerk bound J T^2 / |dT| = 286 mm/s is the smallest.
  const double theta = 0.01 * M_PI / 180;
  const Line kink({0, 0, 0}, {10 * std::cos(theta), 10 * std::sin(theta), 0});
  EXPECT_NEAR(junction_speed_limit(ArcLengthTable(in), ArcLengthTable(kink), l), 50000 * 1e-6 / (2 * std::sin(theta / 2)), 1e-6);
}

std::vector<PathSetpoint> run(ListSource& source) { return test::run_trajectory(source); }

TEST(Trajectory, G61StopsAtTheBlockEndAndG64PassesACollinearJoin) {
  for (bool exact : {true, false}) {
    ListSource source;
    source.move(std::make_unique<Line>(Vector3d(0, 0, 0), Vector3d(50, 0, 0)), 100, exact, 1);
    source.move(std::make_unique<Line>(Vector3d(50, 0, 0), Vector3d(100, 0, 0)), 100, false, 2);
    const auto sp = run(source);
    double slowest_near_join = 1e9;
    for (const PathSetpoint& p : sp)
      if (std::abs(p.machine.x() - 50) < 0.2) slowest_near_join = std::min(slowest_near_join, p.path.v);
    if (exact) EXPECT_LT(slowest_near_join, 1.0);  // within one cycle of standing still
    else EXPECT_NEAR(slowest_near_join, 100.0, 1e-9);
    EXPECT_EQ(sp.back().machine, Vector3d(100, 0, 0));
    EXPECT_TRUE(sp.back().last);
    EXPECT_EQ(sp.back().line, 2);
  }
}

TEST(Trajectory, DwellStaysAtRestForItsTime) {
  ListSource source;
  source.move(std::make_unique<Line>(Vector3d(0, 0, 0), Vector3d(20, 0, 0)), 100);
  source.stop(0.5);
  source.move(std::make_unique<Line>(Vector3d(20, 0, 0), Vector3d(20, 20, 0)), 100);
  const auto sp = run(source);
  int at_rest = 0;
  for (const PathSetpoint& p : sp)
    if ((p.machine - Vector3d(20, 0, 0)).norm() < 1e-12) ++at_rest;
  // 0.5 s at 1 kHz, plus the cycles that land within rounding of the stop on either side.
  EXPECT_GE(at_rest, 500);
  EXPECT_LE(at_rest, 503);
}

TEST(Trajectory, CarriesAMoveOrientationAtItsPathFraction) {
  // FULL_POSE: one rotation about the screw axis whose angle grows with the path length, from the
  // start to the target orientation; a move without one leaves the setpoint's orientation empty.
  const Eigen::Quaterniond start(Eigen::AngleAxisd(0.3, Vector3d::UnitX()));
  const Eigen::Quaterniond target = Eigen::Quaterniond(Eigen::AngleAxisd(1.1, Vector3d(1, 2, 3).normalized())) * start;
  ListSource source;
  source.move(std::make_unique<Line>(Vector3d(0, 0, 0), Vector3d(40, 30, 0)), 100, false, 1);
  RotationalInterpolationInput in;
  in.mode = OrientationMode::full_pose;
  in.start = start;
  in.target = target;
  in.path_length_mm = 50.0;
  source.items.back().orientation = make_rotational_interpolation(in, *source.items.back().curve);
  source.move(std::make_unique<Line>(Vector3d(40, 30, 0), Vector3d(40, 60, 0)), 100, false, 2);
  int oriented = 0;
  for (const PathSetpoint& p : run(source)) {
    if (p.line != 1) {
      EXPECT_FALSE(p.orientation.has_value());
      continue;
    }
    ASSERT_TRUE(p.orientation.has_value());
    ++oriented;
    const double fraction = p.machine.norm() / 50.0;
    EXPECT_NEAR(p.orientation->angularDistance(start), 1.1 * fraction, 1e-9);
    EXPECT_NEAR(p.angular_speed_rad_s, 1.1 / 50.0 * p.path.v, 1e-9);
  }
  EXPECT_GT(oriented, 400);  // 50 mm at up to 100 mm/s
}

TEST(ParameterPredictor, LeavesAStartWhereTheDerivativeIsZero) {
  // Cubic with its first control point doubled (LinuxCNC's G5.2 trident): C'(0) = 0.
  const Nurbs c(3, {{10, 0, 0}, {10, 0, 0}, {20, 20, 0}, {12, 8, 0}}, {}, {0, 0, 0, 0, 1, 1, 1, 1});
  const ArcLengthTable table(c);
  ParameterPredictor predictor(table);
  // It used to stay at u = 0 until the table took over, 14 mm later. Now: s(u) is quadratic at the
  // start, which the first steps resolve to within 1e-4 mm, and from 0.01 mm on as anywhere else.
  double worst_start = 0, worst = 0;
  for (double s = 0.002; s < table.length(); s += 0.002) {
    const double err = std::abs(table.reference_length_at(predictor.next(s).u) - s);
    (s < 0.01 ? worst_start : worst) = std::max(s < 0.01 ? worst_start : worst, err);
  }
  EXPECT_LT(worst_start, 1e-4);
  EXPECT_LT(worst, 1e-6);
}

}  // namespace
}  // namespace nurbsd::planner
