// Cutter radius compensation worked out by hand: a square cut on the outside (convex corners
// rounded by quarter arcs about the corners) and on the inside (concave corners where the offset
// lines meet), an arc offset by the radius, the entry and exit moves, the held move and the blocks
// behind it, and the refusals (gouges and codes LinuxCNC refuses under compensation) at their line.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "RunProgram.hpp"

namespace nurbsd::interp {
namespace {

using Eigen::Vector3d;
using test::run;

struct Move {
  char kind;  // 'L' line, 'R' rapid, 'A' arc
  Vector3d end;
  Vector3d centre = Vector3d::Zero();
  bool clockwise = false;
};

std::vector<Move> moves(const std::string& program, const InterpreterSettings& s = {}) {
  std::vector<Move> out;
  for (const MotionBlock& b : run(program, s)) {
    if (const auto* r = std::get_if<RapidMove>(&b.payload)) out.push_back({'R', r->end});
    if (const auto* l = std::get_if<LinearMove>(&b.payload)) out.push_back({'L', l->end});
    if (const auto* a = std::get_if<ArcMove>(&b.payload))
      out.push_back({'A', a->end, a->centre, a->direction == ArcDirection::clockwise});
  }
  return out;
}

void expect_near(const Vector3d& a, const Vector3d& b) {
  EXPECT_LT((a - b).norm(), 1e-9) << a.transpose() << " vs " << b.transpose();
}

InterpreterSettings with_tool_1(double diameter_mm) {
  InterpreterSettings s;
  Tool t;
  t.diameter_mm = diameter_mm;
  s.tools.set(1, t);
  return s;
}

TEST(CutterComp, OutsideASquareTheCornersAreQuarterArcsAboutTheCorners) {
  // A 10 mm square clockwise with tool 1 (radius 1) on the left: outside it.
  auto m = moves("G0 X0 Y-5\nG41 D1\nG1 X0 Y0 F100\nY10\nX10\nY0\nX0\nG40\nG1 X0 Y-5\nM2\n", with_tool_1(2));
  ASSERT_EQ(m.size(), 10u);
  // Entry (+Y): it ends beside (0,0) on its left, and the first edge goes on straight.
  EXPECT_EQ(m[1].kind, 'L');
  expect_near(m[1].end, Vector3d(-1, 0, 0));
  expect_near(m[2].end, Vector3d(-1, 10, 0));
  const Vector3d corners[] = {{0, 10, 0}, {10, 10, 0}, {10, 0, 0}};
  const Vector3d arc_ends[] = {{0, 11, 0}, {11, 10, 0}, {10, -1, 0}};
  const Vector3d line_ends[] = {{10, 11, 0}, {11, 0, 0}, {0, -1, 0}};
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(m[3 + 2 * i].kind, 'A');
    expect_near(m[3 + 2 * i].centre, corners[i]);
    expect_near(m[3 + 2 * i].end, arc_ends[i]);
    EXPECT_TRUE(m[3 + 2 * i].clockwise);
    EXPECT_EQ(m[4 + 2 * i].kind, 'L');
    expect_near(m[4 + 2 * i].end, line_ends[i]);
  }
  // G40: the exit goes from where the tool stands straight to the programmed point.
  expect_near(m[9].end, Vector3d(0, -5, 0));
}

TEST(CutterComp, InsideASquareTheConcaveCornersAreWhereTheOffsetLinesMeet) {
  // Counter-clockwise with the tool on the left: inside.
  auto m = moves("G0 X5 Y5\nG41 D1\nG1 X5 Y0 F100\nX10\nY10\nX0\nY0\nX5\nG40\nG1 X5 Y5\nM2\n", with_tool_1(2));
  std::vector<Vector3d> ends;
  for (const Move& mv : m) {
    EXPECT_NE(mv.kind, 'A');  // no arc inside
    ends.push_back(mv.end);
  }
  ASSERT_EQ(ends.size(), 8u);
  // The entry (-Y) would end at (6,0), beside (5,0) on its left; the corner to the first edge is
  // concave, so it ends where its offset meets the edge's, y = 1.
  const Vector3d expected[] = {{5, 5, 0}, {6, 1, 0}, {9, 1, 0}, {9, 9, 0}, {1, 9, 0}, {1, 1, 0}, {5, 1, 0}, {5, 5, 0}};
  for (int i = 0; i < 8; ++i) expect_near(ends[i], expected[i]);
}

TEST(CutterComp, AnArcIsOffsetByTheRadiusAboutTheSameCentre) {
  // A half circle of radius 5 about (5,0), clockwise over the top, tool (radius 1) on the left: outside.
  auto m = moves("G0 X0 Y-5\nG41.1 D2\nG1 X0 Y0 F100\nG2 X10 Y0 I5 J0\nG40\nG1 X10 Y-5\nM2\n");
  ASSERT_EQ(m.size(), 4u);
  expect_near(m[1].end, Vector3d(-1, 0, 0));  // entry +Y: left is -X
  EXPECT_EQ(m[2].kind, 'A');
  expect_near(m[2].centre, Vector3d(5, 0, 0));
  expect_near(m[2].end, Vector3d(11, 0, 0));
  EXPECT_TRUE(m[2].clockwise);
  expect_near(m[3].end, Vector3d(10, -5, 0));
}

TEST(CutterComp, ANegativeDiameterCutsOnTheOtherSide) {
  auto left = moves("G0 X-5 Y0\nG41.1 D-2\nG1 X0 Y0 F100\nX10\nG40\nX20\nM2\n");
  auto right = moves("G0 X-5 Y0\nG42.1 D2\nG1 X0 Y0 F100\nX10\nG40\nX20\nM2\n");
  ASSERT_EQ(left.size(), right.size());
  for (std::size_t i = 0; i < left.size(); ++i) expect_near(left[i].end, right[i].end);
  expect_near(right[1].end, Vector3d(0, -1, 0));
}

TEST(CutterComp, RadiusZeroMovesAsProgrammed) {
  auto m = moves("G0 X-5 Y0\nG41 D0\nG1 X0 Y0 F100\nX10\nY10\nG40\nX20\nM2\n");
  ASSERT_EQ(m.size(), 5u);
  expect_near(m[2].end, Vector3d(10, 0, 0));
  expect_near(m[3].end, Vector3d(10, 10, 0));
}

TEST(CutterComp, WithoutDTheToolInTheSpindleIsUsed) {
  auto m = moves("T1 M6\nG0 X-5 Y0\nG41\nG1 X0 Y0 F100\nX10\nG40\nX20\nM2\n", with_tool_1(4));
  ASSERT_EQ(m.size(), 4u);
  expect_near(m[1].end, Vector3d(0, 2, 0));
}

TEST(CutterComp, TheMoveIsHeldUntilTheNextOneAndWhatFollowsItStaysBehindIt) {
  auto blocks = run("G0 X-5 Y0\nG41.1 D2\nG1 X0 Y0 F100\nM8\nX10\nG40\nX20\nM2\n");
  std::vector<std::string> order;
  for (const MotionBlock& b : blocks) {
    if (std::holds_alternative<LinearMove>(b.payload)) order.push_back(fmt::format("L{}", b.source.line));
    if (const auto* e = std::get_if<MachineEvent>(&b.payload)) order.push_back(to_string(e->kind));
  }
  const std::vector<std::string> expected = {"L3", to_string(EventKind::coolant_flood), "L5", "L7",
                                             to_string(EventKind::program_end)};
  EXPECT_EQ(order, expected);
}

TEST(CutterComp, AZMoveBetweenTwoEdgesKeepsTheToolWhereItIs) {
  auto m = moves("G0 X-5 Y0\nG41.1 D2\nG1 X0 Y0 F100\nX10\nZ-2\nY10\nG40\nX20\nM2\n");
  ASSERT_EQ(m.size(), 6u);
  // The edge (+X) ends at (10,1), Z-2 runs there; the left turn to +Y is a concave corner on the
  // left, which moves the ends of both held moves to where the offsets meet, (9,1).
  expect_near(m[2].end, Vector3d(9, 1, 0));
  expect_near(m[3].end, Vector3d(9, 1, -2));
  expect_near(m[4].end, Vector3d(9, 10, -2));
}

// The refusals, at the line that causes them, with LinuxCNC's sentence.
TEST(CutterComp, AnEntryMoveNoLongerThanTheRadiusIsRefused) {
  EXPECT_PROGRAM_ERROR("G0 X0 Y0\nG41.1 D4\nG1 X1.5 F100\n", 3, 1,
                       "Length of cutter compensation entry move is not greater than the tool radius");
}

TEST(CutterComp, AConcaveCornerTheToolCannotEnterIsRefused) {
  EXPECT_PROGRAM_ERROR("G0 X0 Y0 Z0\nG41.1 D.25\nG1 X1 F1\nX2\nY.1\nX1\nG40\nX2\n", 6, 1,
                       "Straight feed in concave corner cannot be reached by the tool without gouging");
}

TEST(CutterComp, AnArcSmallerThanTheToolOnItsInsideIsRefused) {
  EXPECT_PROGRAM_ERROR("G0 X-5 Y0\nG41.1 D4\nG1 X0 Y0 F100\nX5\nG3 X6 Y1 I0 J1\n", 5, 1,
                       "Tool radius not less than arc radius with comp");
}

TEST(CutterComp, TheMoveAfterG40MustBeStraight) {
  EXPECT_PROGRAM_ERROR("G0 X0 Y0 Z0\nG41.1 D.25\nG1 X1 F1\nX2\nG40\nG2 I1\n", 6, 1,
                       "The move just after exiting cutter compensation mode must be straight, not an arc");
}

TEST(CutterComp, CodesLinuxCncRefusesUnderCompensationAreRefused) {
  const std::string on = "G0 X-5 Y0\nG41.1 D2\nG1 X0 Y0 F100\n";
  EXPECT_PROGRAM_ERROR(on + "G81 X1 Y1 Z-1 R1\n", 4, 1, "Cannot use canned cycles with cutter compensation on");
  EXPECT_PROGRAM_ERROR(on + "G28 G91 Z0\n", 4, 1, "Cannot use g28 or g30 with cutter radius comp");
  EXPECT_PROGRAM_ERROR(on + "G53 G0 Z0\n", 4, 1, "Cannot use g53 with cutter radius comp");
  EXPECT_PROGRAM_ERROR(on + "G92 X0\n", 4, 1, "Cannot change axis offsets with cutter radius comp");
  EXPECT_PROGRAM_ERROR(on + "G55\n", 4, 1, "Cannot change coordinate systems with cutter radius compensation on");
  EXPECT_PROGRAM_ERROR(on + "G18\n", 4, 1, "Cannot change planes with cutter radius compensation on");
  EXPECT_PROGRAM_ERROR(on + "G41 D1\n", 4, 1, "Cannot turn cutter radius comp on when on");
  EXPECT_PROGRAM_ERROR(on + "G6.2 P4 K0 X0 Y0 Z0 R1\n", 4, 1, "Cannot convert spline with cutter radius compensation");
  EXPECT_PROGRAM_ERROR(on + "M62 P1\n", 4, 1, "Cannot set motion digital output with cutter radius compensation on");
  EXPECT_PROGRAM_ERROR("G0 X-5 Y0\nG81 X-5 Y0 Z-1 R1 F100\nG41.1 D2\nX0 Y0\n", 4, 1,
                       "Cannot use canned cycles with cutter compensation on");
  EXPECT_PROGRAM_ERROR(on + "o1 repeat [20000]\nM9\no1 endrepeat\n", 5, 1, "more than 10000 blocks came between");
  EXPECT_PROGRAM_ERROR("G41.1 D2 L3\n", 1, 10, "lathe tool");
  EXPECT_PROGRAM_ERROR("G41 D7\n", 1, 5, "tool 7 is not in the tool table");
  EXPECT_PROGRAM_ERROR("G41.1\n", 1, 1, "G41.1 with no D word");
}

TEST(CutterComp, TheErrorNamesFileLineAndColumn) {
  ProgramError e = test::error_of("G0 X0 Y0\n  G41.1 D4 G1 X1.5 F100\n");
  EXPECT_EQ(std::string(e.what()).rfind("test.ngc:2:12: error: cutter compensation: the entry move is 1.5000 mm", 0),
            0u)
      << e.what();
}

}  // namespace
}  // namespace nurbsd::interp
