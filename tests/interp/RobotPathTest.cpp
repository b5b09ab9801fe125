// Robot blocks as curves: LIN, CIRC through three points and by CA, SPLINE runs through their points.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>

#include "interp/krl/KrlInterpreter.hpp"
#include "interp/krl/RobotPath.hpp"
#include "planner/arclength/ArcLengthTable.hpp"
#include "planner/geometry/CircularArc.hpp"
#include "planner/geometry/InterpolatingSpline.hpp"
#include "planner/geometry/Nurbs.hpp"

namespace nurbsd::interp::krl {
namespace {

constexpr double pi = std::numbers::pi;

std::vector<RobotBlock> blocks(const std::string& body) {
  std::istringstream in("DEF t()\nPTP {X 0, Y 0, Z 0, A 0, B 90, C 0}\n$VEL.CP = 0.1\n" + body + "END\n");
  KrlInterpreter krl(in, "path.src");
  std::vector<RobotBlock> out;
  while (auto b = krl.next_block()) out.push_back(std::move(*b));
  return out;
}

const Eigen::Isometry3d kHome = [] {
  Eigen::Isometry3d f = Eigen::Isometry3d::Identity();
  f.linear() = Eigen::AngleAxisd(pi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();  // A 0 B 90 C 0
  return f;
}();

TEST(RobotPath, LinIsALineAndOrientationsAreTheToolZFrame) {
  const auto b = blocks("LIN {X 30, Y 40, Z 0, A 90, B 90, C 0}\n");
  const auto segs = robot_segments(b[1], kHome);
  ASSERT_EQ(segs.size(), 1u);
  EXPECT_NEAR(planner::ArcLengthTable(*segs[0].curve).length(), 50.0, 1e-9);
  // B 90: KUKA tool X points down (-Z); the modes' frame has its Z there.
  EXPECT_LT((segs[0].start_orientation * Eigen::Vector3d::UnitZ() - Eigen::Vector3d(0, 0, -1)).norm(), 1e-12);
  EXPECT_LT((segs[0].target_orientation * Eigen::Vector3d::UnitZ() - Eigen::Vector3d(0, 0, -1)).norm(), 1e-12);
  // A 90 turns KUKA's tool Y (= the frame's Y) from +Y to -X.
  EXPECT_LT((segs[0].target_orientation * Eigen::Vector3d::UnitY() - Eigen::Vector3d(-1, 0, 0)).norm(), 1e-12);
}

TEST(RobotPath, CircThroughThreePoints) {
  const auto b = blocks("CIRC {X 10, Y 10, Z 0}, {X 20, Y 0, Z 0}\n");
  const auto segs = robot_segments(b[1], kHome);
  const auto& arc = dynamic_cast<const planner::CircularArc&>(*segs[0].curve);
  EXPECT_LT((arc.centre() - Eigen::Vector3d(10, 0, 0)).norm(), 1e-12);
  EXPECT_NEAR(arc.radius(), 10.0, 1e-12);
  EXPECT_NEAR(std::abs(arc.sweep()), pi, 1e-12);
  EXPECT_LT((arc.point(0.5) - Eigen::Vector3d(10, 10, 0)).norm(), 1e-9) << "through the auxiliary point";
  EXPECT_LT((arc.point(1.0) - Eigen::Vector3d(20, 0, 0)).norm(), 1e-9);
}

TEST(RobotPath, CircWithAngleTurnsByIt) {
  const auto b = blocks("CIRC {X 10, Y 10, Z 0}, {X 20, Y 0, Z 0}, CA 270\nCIRC {X 10, Y 10, Z 0}, {X 20, Y 0, Z 0}, CA 360\n");
  const auto first = robot_segments(b[1], kHome), second = robot_segments(b[2], kHome);
  const auto& three_quarters = dynamic_cast<const planner::CircularArc&>(*first[0].curve);
  EXPECT_NEAR(std::abs(three_quarters.sweep()), 1.5 * pi, 1e-12);
  EXPECT_LT((three_quarters.point(1.0) - Eigen::Vector3d(10, -10, 0)).norm(), 1e-9);
  const auto& full = dynamic_cast<const planner::CircularArc&>(*second[0].curve);
  EXPECT_NEAR(std::abs(full.sweep()), 2 * pi, 1e-12);
}

TEST(RobotPath, SplineRunsPassThroughTheirPointsThenLineAndArc) {
  const auto b = blocks("SPLINE\nSPL {X 10, Y 5}\nSPL {X 20, Y 0}\nSPL {X 30, Y 5}\nSLIN {X 40, Y 5}\n"
                        "SCIRC {X 45, Y 10}, {X 40, Y 15}\nENDSPLINE\n");
  const auto segs = robot_segments(b[1], kHome);
  ASSERT_EQ(segs.size(), 3u);
  // The SPL run is the interpolating spline through the current position and its points.
  const std::vector<Eigen::Vector3d> pts = {{0, 0, 0}, {10, 5, 0}, {20, 0, 0}, {30, 5, 0}};
  const planner::InterpolatingSpline expected = planner::interpolate_points(pts);
  const auto& spl = dynamic_cast<const planner::Nurbs&>(*segs[0].curve);
  EXPECT_EQ(spl.knots(), expected.curve.knots());
  for (std::size_t k = 0; k < pts.size(); ++k)
    EXPECT_LT((spl.point(expected.parameters[k]) - pts[k]).norm(), 1e-10) << k;
  EXPECT_LT((segs[1].curve->point(1) - Eigen::Vector3d(40, 5, 0)).norm(), 1e-12);
  const auto& arc = dynamic_cast<const planner::CircularArc&>(*segs[2].curve);
  EXPECT_LT((arc.centre() - Eigen::Vector3d(40, 10, 0)).norm(), 1e-9);
  EXPECT_EQ(segs[2].source.line, 9);
}

TEST(RobotPath, CircInLineIsAnErrorAtTheBlock) {
  const auto b = blocks("CIRC {X 10, Y 0, Z 0}, {X 20, Y 0, Z 0}\n");
  try {
    robot_segments(b[1], kHome);
    ADD_FAILURE();
  } catch (const ProgramError& e) {
    EXPECT_EQ(e.where().line, 4);
    EXPECT_EQ(e.where().column, 1);
    EXPECT_EQ(e.message(), "CIRC: the start, auxiliary and target points are in line");
  }
}

}  // namespace
}  // namespace nurbsd::interp::krl
