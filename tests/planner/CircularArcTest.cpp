#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "ExpectThrowWith.hpp"
#include "FiniteDifference.hpp"
#include "planner/arclength/ArcLengthTable.hpp"
#include "planner/geometry/CircularArc.hpp"

namespace nurbsd::planner {
namespace {

using std::numbers::pi;

TEST(CircularArc, QuarterCircleInXyCounterClockwise) {
  const CircularArc arc({10, 0, 0}, {0, 10, 0}, {0, 0, 0}, {0, 0, 1}, ArcDirection::counter_clockwise);
  EXPECT_NEAR(arc.sweep(), pi / 2, 1e-15);
  EXPECT_NEAR(arc.radius(), 10.0, 1e-15);
  for (double u = 0; u <= 1.0; u += 0.125) {
    const double phi = pi / 2 * u;
    EXPECT_LT((arc.point(u) - Eigen::Vector3d(10 * std::cos(phi), 10 * std::sin(phi), 0)).norm(), 1e-13);
  }
}

TEST(CircularArc, ClockwiseTakesTheLongWayRound) {
  const CircularArc arc({10, 0, 0}, {0, 10, 0}, {0, 0, 0}, {0, 0, 1}, ArcDirection::clockwise);
  EXPECT_NEAR(arc.sweep(), -3 * pi / 2, 1e-14);
  EXPECT_LT((arc.point(0.5) - Eigen::Vector3d(10 * std::cos(-3 * pi / 4), 10 * std::sin(-3 * pi / 4), 0)).norm(),
            1e-13);
  EXPECT_LT((arc.point(1.0) - Eigen::Vector3d(0, 10, 0)).norm(), 1e-13);
}

TEST(CircularArc, StartEqualToEndIsAFullTurnAndTurnsAdd) {
  const CircularArc full({5, 0, 0}, {5, 0, 0}, {0, 0, 0}, {0, 0, 1}, ArcDirection::counter_clockwise);
  EXPECT_NEAR(full.sweep(), 2 * pi, 1e-15);
  const CircularArc three({5, 0, 0}, {0, 5, 0}, {0, 0, 0}, {0, 0, 1}, ArcDirection::clockwise, 2);
  EXPECT_NEAR(three.sweep(), -(3 * pi / 2 + 4 * pi), 1e-13);
  EXPECT_NEAR(ArcLengthTable(three).length(), 5 * (3 * pi / 2 + 4 * pi), 1e-8);
}

// The radius tolerance bounds a spiral (G-code accepts 100x LinuxCNC's 0.028 mm), not the closing of a
// circle: a quarter turn of radius 1.78 mm whose end lies 2.5 mm from its start is a quarter turn (the
// limits property test, seed 20262098, ran it as a full circle and jumped 2.5 mm to the next move).
TEST(CircularArc, AnEndNearTheStartWithinTheSpiralToleranceIsNoFullTurn) {
  const Eigen::Vector3d start(75.4522, 37.4648, 0), centre = start - Eigen::Vector3d(1.7343, 0.4116, 0);
  const Eigen::Vector3d end(74.1154, 35.3156, 0);
  const CircularArc arc(start, end, centre, {0, 0, 1}, ArcDirection::clockwise, 0, 2.83);
  const double expected = std::atan2((end - centre).y(), (end - centre).x()) - std::atan2((start - centre).y(), (start - centre).x());
  EXPECT_NEAR(arc.sweep(), expected, 1e-12);
  EXPECT_LT((arc.point(1.0) - end).norm(), 1e-4);  // the end's radius differs by 2e-5 mm
  const CircularArc closed(start, start + Eigen::Vector3d(5e-7, 0, 0), centre, {0, 0, 1}, ArcDirection::clockwise, 0, 2.83);
  EXPECT_NEAR(closed.sweep(), -2 * pi, 1e-6);
}

TEST(CircularArc, AnyPlaneMatchesARotationAboutTheNormal) {
  const Eigen::Vector3d n = Eigen::Vector3d(1, 2, -1).normalized();
  const Eigen::Vector3d c(3, -4, 7);
  const Eigen::Vector3d start = c + 25.0 * n.unitOrthogonal();
  const double angle = 2.2;
  const Eigen::Vector3d end = c + Eigen::AngleAxisd(angle, n) * (start - c);
  // The centre given anywhere on the axis.
  const CircularArc arc(start, end, c + 40.0 * n, n, ArcDirection::counter_clockwise);
  EXPECT_NEAR(arc.sweep(), angle, 1e-12);
  for (double u = 0; u <= 1.0; u += 0.05) {
    const Eigen::Vector3d expected = c + Eigen::AngleAxisd(angle * u, n) * (start - c);
    EXPECT_LT((arc.point(u) - expected).norm(), 1e-11) << "u " << u;
  }
  EXPECT_NEAR(ArcLengthTable(arc).length(), 25.0 * angle, 1e-9);
}

TEST(CircularArc, HelixRisesLinearlyAndHasTheHelixLength) {
  // One and a half turns about Y (G18), rising 30 mm.
  const Eigen::Vector3d start(8, 0, 0);
  const CircularArc helix(start, Eigen::Vector3d(-8, 30, 0), {0, 0, 0}, {0, 1, 0}, ArcDirection::counter_clockwise, 1);
  EXPECT_NEAR(helix.sweep(), 3 * pi, 1e-13);
  EXPECT_NEAR(helix.rise(), 30.0, 1e-15);
  for (double u = 0; u <= 1.0; u += 0.1) {
    const Eigen::Vector3d p = helix.point(u);
    EXPECT_NEAR(p.y(), 30.0 * u, 1e-12);
    EXPECT_NEAR(std::hypot(p.x(), p.z()), 8.0, 1e-12);
  }
  const double expected = std::hypot(8.0 * 3 * pi, 30.0);
  EXPECT_NEAR(ArcLengthTable(helix).length(), expected, 1e-9);
}

TEST(CircularArc, DerivativesMatchCentralDifferences) {
  // A helix whose end radius differs a little (within tolerance): all terms of the derivatives act.
  const CircularArc arc({10, 0, 0}, {0, -10.00005, 4}, {0, 0, 0}, {0, 0, 1}, ArcDirection::clockwise, 1, 1e-4);
  for (double u = 0.05; u < 1.0; u += 0.07) {
    const auto d = arc.derivatives(u);
    for (int k = 1; k <= 3; ++k) {
      const Eigen::Vector3d analytic = k == 1 ? d.d1 : k == 2 ? d.d2 : d.d3;
      const Eigen::Vector3d numeric = test::central_difference(arc, u, k, 1e-6);
      EXPECT_LT((analytic - numeric).norm(), 1e-6 * analytic.norm()) << "order " << k << " u " << u;
    }
  }
  EXPECT_LT((arc.point(1.0) - Eigen::Vector3d(0, -10.00005, 4)).norm(), 1e-12) << "ends on the programmed point";
}

TEST(CircularArc, RejectsInconsistentArcs) {
  EXPECT_THROW_WITH(CircularArc({10, 0, 0}, {0, 11, 0}, {0, 0, 0}, {0, 0, 1}, ArcDirection::clockwise),
                    std::invalid_argument, "radius");
  EXPECT_THROW_WITH(CircularArc({0, 0, 5}, {0, 1, 0}, {0, 0, 0}, {0, 0, 1}, ArcDirection::clockwise),
                    std::invalid_argument, "axis");
  EXPECT_THROW_WITH(CircularArc({1, 0, 0}, {0, 1, 0}, {0, 0, 0}, {0, 0, 0}, ArcDirection::clockwise),
                    std::invalid_argument, "zero vector");
  EXPECT_THROW_WITH(CircularArc({1, 0, 0}, {0, 1, 0}, {0, 0, 0}, {0, 0, 1}, ArcDirection::clockwise, -1),
                    std::invalid_argument, "full_turns");
}

}  // namespace
}  // namespace nurbsd::planner
