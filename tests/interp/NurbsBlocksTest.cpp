// Fanuc G06.2 and the LinuxCNC G6.2 and G5.2/G5.3 dialects: the curves as written, and every
// validation pointing at the offending word.

#include <gtest/gtest.h>

#include "RunProgram.hpp"

namespace nurbsd::interp {
namespace {

using test::only;
using test::run;
using Eigen::Vector3d;

TEST(FanucNurbs, CurveAsWritten) {
  auto blocks = run(
      "G0 X0 Y0 Z0\n"
      "G1 F600\n"
      "G06.2 P3 K0 X0 Y0 Z0 R1\n"
      "K0 X10 Y0 R2\n"
      "K0 X10 Y10\n"
      "K1 X20 Z5\n"
      "K2\nK2\nK2\n"
      "G1 X0\n");
  auto curves = only<NurbsMove>(blocks);
  ASSERT_EQ(curves.size(), 1u);
  const NurbsMove& c = curves[0];
  EXPECT_EQ(c.order, 3);
  EXPECT_EQ(c.knots, (std::vector<double>{0, 0, 0, 1, 2, 2, 2}));
  EXPECT_EQ(c.weights, (std::vector<double>{1, 2, 1, 1}));
  ASSERT_EQ(c.control_points.size(), 4u);
  EXPECT_EQ(c.control_points[1], Vector3d(10, 0, 0));
  EXPECT_EQ(c.control_points[2], Vector3d(10, 10, 0));
  EXPECT_EQ(c.control_points[3], Vector3d(20, 10, 5));  // Y left out: the previous point's
  EXPECT_EQ(c.dialect, NurbsDialect::fanuc_g06_2);
  const MotionBlock& curve_block = blocks[1];
  EXPECT_EQ(curve_block.source.line, 3);
  EXPECT_EQ(curve_block.source.column, 1);
  EXPECT_DOUBLE_EQ(curve_block.modal.feed_mm_s, 10.0);
  // The move after it leaves from the last control point.
  auto lines = only<LinearMove>(blocks);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].end, Vector3d(0, 10, 5));
}

TEST(FanucNurbs, OrderDefaultsToFourAndKnotsMayBeAnyReals) {
  auto c = only<NurbsMove>(run("G1 F60\nG6.2 K-0.5 X0\nK-0.5 X1\nK-0.5 X2\nK-0.5 X3\nK0.25 X4\n"
                               "K1.75\nK1.75\nK1.75\nK1.75\n"));
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].order, 4);
  EXPECT_EQ(c[0].knots, (std::vector<double>{-0.5, -0.5, -0.5, -0.5, 0.25, 1.75, 1.75, 1.75, 1.75}));
}

TEST(FanucNurbs, FeedOnTheOpeningBlock) {
  auto blocks = run("G06.2 P2 K0 X0 Y0 Z0 R1 F1200\nK0 X1\nK1\nK1\n");
  ASSERT_EQ(blocks.size(), 1u);
  EXPECT_DOUBLE_EQ(blocks[0].modal.feed_mm_s, 20.0);
  EXPECT_EQ(std::get<NurbsMove>(blocks[0].payload).control_points.size(), 2u);
}

TEST(FanucNurbs, IncrementalControlPointsFollowThePreviousOne) {
  auto c = only<NurbsMove>(run("G0 X1 Y1\nG91 G1 F60\nG6.2 P2 K0 X0 Y0\nK0 X5 Y1\nK1 Z2\nK2\nK2\n"));
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].control_points,
            (std::vector<Vector3d>{{1, 1, 0}, {6, 2, 0}, {6, 2, 2}}));
}

TEST(FanucNurbs, InchControlPoints) {
  auto c = only<NurbsMove>(run("G20 G1 F60\nG6.2 P2 K0 X0\nK0 X1\nK1\nK1\n"));
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].control_points[1], Vector3d(25.4, 0, 0));
}

TEST(FanucNurbs, PAsDegreeSwitch) {
  InterpreterSettings s;
  s.nurbs_p_is_degree = true;
  auto c = only<NurbsMove>(run("G1 F60\nG6.2 P1 K0 X0\nK0 X1\nK1\nK1\n", s));
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].order, 2);
}

TEST(LinuxCncNurbs, G6_2OnEveryBlockWithQReportedBeforeTheCurve) {
  auto blocks = run(
      "G0 X-90.2237 Y34.3617\nF290\n"
      "G6.2 X-90.2237 Y34.3617 R1 K0 P3 Q2\n"
      "G6.2 X-89.8760 Y38.9349 R1 K0\n"
      "    X-89.0291 Y50.0752 R1.5 K0\n"
      "G6.2 K1\nG6.2 K1\nG6.2 K1\n");
  ASSERT_EQ(blocks.size(), 3u);
  auto q = std::get<MachineEvent>(blocks[1].payload);
  EXPECT_EQ(q.kind, EventKind::nurbs_method);
  EXPECT_EQ(q.value, 2.0);
  EXPECT_EQ(blocks[1].source.column, 34);
  auto c = std::get<NurbsMove>(blocks[2].payload);
  EXPECT_EQ(c.order, 3);
  EXPECT_EQ(c.knots, (std::vector<double>{0, 0, 0, 1, 1, 1}));
  EXPECT_EQ(c.weights, (std::vector<double>{1, 1, 1.5}));
  EXPECT_EQ(c.control_points[2], Vector3d(-89.0291, 50.0752, 0));
}

TEST(LinuxCncNurbs, PlanesUseTheAxisWordsAsWritten) {
  auto c = only<NurbsMove>(run("G19 G0 Y0 Z100\nF60\nG6.2 Y0 Z100 R1 K0 P2 Q1\nY10 Z100 R1 K0\n"
                               "G6.2 K1\nG6.2 K1\n"));
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].control_points[1], Vector3d(0, 10, 100));
}

TEST(LinuxCncSpline, G5_2WithWeightOnTheOpeningBlock) {
  // LinuxCNC's documented example: the current position is the first point, weighted P1.
  auto c = only<NurbsMove>(run("G17 G0 X0 Y0\nF100\nG5.2 P1 L3\n X0 Y1 P1\n X2 Y2 P1\n X2 Y0 P1\n"
                               " X0 Y0 P2\nG5.3\n"));
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].dialect, NurbsDialect::linuxcnc_g5_2);
  EXPECT_EQ(c[0].order, 3);
  EXPECT_EQ(c[0].control_points,
            (std::vector<Vector3d>{{0, 0, 0}, {0, 1, 0}, {2, 2, 0}, {2, 0, 0}, {0, 0, 0}}));
  EXPECT_EQ(c[0].weights, (std::vector<double>{1, 1, 1, 1, 2}));
  EXPECT_EQ(c[0].knots, (std::vector<double>{0, 0, 0, 1, 2, 3, 3, 3}));
}

TEST(LinuxCncSpline, G5_2WithAPointOnTheOpeningBlock) {
  auto blocks = run("G0 X1 Y1\nG1 F60\nG5.2 X3.5 Y-1.5 P2\n X5 Y1\n X6 Y2 P0.5\nG5.3\nG0 X0\n");
  auto c = only<NurbsMove>(blocks);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].control_points,
            (std::vector<Vector3d>{{1, 1, 0}, {3.5, -1.5, 0}, {5, 1, 0}, {6, 2, 0}}));
  EXPECT_EQ(c[0].weights, (std::vector<double>{1, 2, 1, 0.5}));
  EXPECT_EQ(c[0].knots, (std::vector<double>{0, 0, 0, 1, 2, 2, 2}));
  EXPECT_EQ(only<RapidMove>(blocks).back().end, Vector3d(0, 2, 0));
}

TEST(FanucNurbs, Validations) {
  const std::string head = "G1 F60\n";
  EXPECT_PROGRAM_ERROR(head + "G6.2 P7 K0 X0\n", 2, 6, "NURBS order: P7 is out of range, expected an integer from 2 to 6");
  EXPECT_PROGRAM_ERROR(head + "G6.2 P2.5 K0 X0\n", 2, 6, "NURBS order");
  EXPECT_PROGRAM_ERROR(head + "G6.2 P2 X0\n", 2, 1, "G6.2 needs a knot K");
  EXPECT_PROGRAM_ERROR(head + "G6.2 P2 K0 X0 Y3\n", 2, 12, "the first NURBS control point (X0.0000 Y3.0000 Z0.0000) must be the current position (X0.0000 Y0.0000 Z0.0000)");
  EXPECT_PROGRAM_ERROR(head + "G6.2 P2 K0 X0 R0\n", 2, 15, "NURBS weight R0 must be greater than 0");
  EXPECT_PROGRAM_ERROR(head + "G6.2 P2 K0 X0\nK0 X1 R-1\n", 3, 7, "NURBS weight R-1 must be greater than 0");
  EXPECT_PROGRAM_ERROR(head + "G6.2 P2 K0 X0\nK1 X1\n", 3, 1, "the first 2 knots must be equal (clamped start): K1 differs from K0");
  EXPECT_PROGRAM_ERROR(head + "G6.2 P2 K1 X0\nK1 X1\nK0.5 X2\n", 4, 1, "knot K0.5 is smaller than the knot before it (K1)");
  EXPECT_PROGRAM_ERROR(head + "G6.2 P2 K0 X0\nK0 X1\nK0 X2\n", 4, 1, "start knot K0 repeats more than 2 (the order) times");
  EXPECT_PROGRAM_ERROR(head + "G6.2 P3 K0 X0\nK0 X1\nK0 X2\nK1 X3\nK1 X4\nK1 X5\n", 7, 1, "interior knot K1 repeats 3 times: at most the degree (2)");
  EXPECT_PROGRAM_ERROR(head + "G6.2 P2 K0 X0\nK0 X1\nK1\nK2\n", 5, 1, "the last 2 knots must be equal (clamped end): K2 differs from K1");
  EXPECT_PROGRAM_ERROR(head + "G6.2 P3 K0 X0\nK0 X1\nK1\n", 4, 1, "needs at least 3 control points before its end knots; it has 2");
  EXPECT_PROGRAM_ERROR(head + "G6.2 P2 K0 X0\nK0 X1\nK0\n", 4, 1, "end knot K0 must be greater than the start knot K0");
  EXPECT_PROGRAM_ERROR(head + "G6.2 P2 K0 X0\nK0 X1\nK1 X2\nK1\n", 5, 1, "end knot K1 equals the last control point's knot");
  EXPECT_PROGRAM_ERROR(head + "G6.2 P2 K0 X0\nK0 X1\nK1\nK1 X3\n", 5, 1, "control point after the end knots");
  EXPECT_PROGRAM_ERROR(head + "G6.2 P2 K0 X0\nX1\n", 3, 1, "every NURBS control point needs its knot K");
  EXPECT_PROGRAM_ERROR(head + "G6.2 P2 K0 X0\nK0 X1\nK1\nG1 X5\n", 5, 1, "G1 before the end of the G6.2 curve started at 2:1: it needs 2 knot-only K blocks to end, 1 given");
  EXPECT_PROGRAM_ERROR(head + "G6.2 P2 K0 X0\nK0 X1 M3\n", 3, 7, "M3 inside the G6.2 curve started at 2:1");
  EXPECT_PROGRAM_ERROR(head + "G6.2 P2 K0 X0\nK0 X1 F100\n", 3, 7, "F100 inside the G6.2 curve started at 2:1");
  EXPECT_PROGRAM_ERROR(head + "G6.2 P2 K0 X0\nK0 X1\nK1\n", 2, 1, "the program ends inside this G6.2 curve: it needs 2 knot-only K blocks to end, 1 given");
  EXPECT_PROGRAM_ERROR("%\n" + head + "G6.2 P2 K0 X0\n%\n", 3, 1, "the program ends inside this G6.2 curve");
  EXPECT_PROGRAM_ERROR("G6.2 P2 K0 X0\n", 1, 1, "G6.2 needs a feed rate");
}

TEST(FanucNurbs, DegreeSwitchValidation) {
  InterpreterSettings s;
  s.nurbs_p_is_degree = true;
  ProgramError e = test::error_of("G1 F60\nG6.2 P6 K0 X0\n", s);
  EXPECT_EQ(e.where().column, 6);
  EXPECT_NE(e.message().find("NURBS degree (P is read as the degree): P6 is out of range, expected an integer from 1 to 5"), std::string::npos) << e.what();
}

TEST(LinuxCncSpline, Validations) {
  const std::string head = "G1 F60\n";
  EXPECT_PROGRAM_ERROR(head + "G5.3\n", 2, 1, "G5.3 without a G5.2 spline to end");
  EXPECT_PROGRAM_ERROR(head + "G5.2 X1 Y1\nG5.3\n", 3, 1, "a G5.2 spline of order L3 needs at least 3 control points (the current position counts as the first); it has 2");
  EXPECT_PROGRAM_ERROR(head + "G5.2 X1 Y1 P0\n", 2, 12, "G5.2 weight P0 must be greater than 0");
  EXPECT_PROGRAM_ERROR(head + "G5.2 P0 L3\n", 2, 6, "G5.2 weight P0 must be greater than 0");
  EXPECT_PROGRAM_ERROR(head + "G5.2 X1 Y1\nP2\n", 3, 1, "a G5.2 weight P needs a control point");
  EXPECT_PROGRAM_ERROR(head + "G5.2 X1 Y1\nG1 X2\n", 3, 1, "G1 inside the G5.2 spline started at 2:1");
  EXPECT_PROGRAM_ERROR(head + "G5.2 X1 Y1\nX2 K1\n", 3, 4, "K1 inside the G5.2 spline started at 2:1");
  EXPECT_PROGRAM_ERROR(head + "G5.2 X1 Y1\nX2\nX3\nG5.3 X4\n", 5, 6, "X4 on the G5.3 line");
  EXPECT_PROGRAM_ERROR(head + "G5.2 X1 Y1\nX2\n", 2, 1, "the program ends inside this G5.2 spline: expected G5.3");
  EXPECT_PROGRAM_ERROR(head + "G5.2 X1 L9\n", 2, 9, "G5.2 order L: L9 is out of range");
  EXPECT_PROGRAM_ERROR("G5.2 X1 Y1\n", 1, 1, "G5.2 needs a feed rate");
  EXPECT_PROGRAM_ERROR(head + "G5.2 X1 Y1\nX2 Y0\nG5.3\nX5\n", 5, 1, "X5 with no motion mode active");
}

}  // namespace
}  // namespace nurbsd::interp
