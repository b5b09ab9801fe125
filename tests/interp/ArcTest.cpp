// G2/G3 in all three planes, both centre forms, full circles and helices: centres from hand
// geometry, and LinuxCNC's radius checks.

#include <gtest/gtest.h>

#include "RunProgram.hpp"

namespace nurbsd::interp {
namespace {

using test::only;
using test::run;
using Eigen::Vector3d;

ArcMove single_arc(const std::string& program) {
  auto arcs = only<ArcMove>(run(program));
  EXPECT_EQ(arcs.size(), 1u);
  return arcs.empty() ? ArcMove{} : arcs[0];
}

void expect_near(const Vector3d& a, const Vector3d& b) { EXPECT_LT((a - b).norm(), 1e-12) << a.transpose() << " vs " << b.transpose(); }

TEST(Arc, IncrementalCentreIsTheDefault) {
  ArcMove a = single_arc("G0 X1 Y0\nG3 X0 Y1 I-1 J0 F60\n");
  expect_near(a.start, {1, 0, 0});
  expect_near(a.end, {0, 1, 0});
  expect_near(a.centre, {0, 0, 0});
  expect_near(a.normal, {0, 0, 1});
  EXPECT_EQ(a.direction, ArcDirection::counter_clockwise);
  EXPECT_EQ(a.extra_turns, 0);
}

TEST(Arc, AbsoluteCentreWithG90_1) {
  ArcMove a = single_arc("G90.1 G0 X1 Y0\nG2 X-1 Y0 I0 J0 F60\n");
  expect_near(a.centre, {0, 0, 0});
  EXPECT_EQ(a.direction, ArcDirection::clockwise);
}

TEST(Arc, RadiusFormPicksTheSideByDirectionAndSign) {
  // From (1,0) to (0,1) with radius 1: the centre is (0,0) or (1,1).
  expect_near(single_arc("G0 X1\nG3 X0 Y1 R1 F60\n").centre, {0, 0, 0});
  expect_near(single_arc("G0 X1\nG2 X0 Y1 R1 F60\n").centre, {1, 1, 0});
  expect_near(single_arc("G0 X1\nG3 X0 Y1 R-1 F60\n").centre, {1, 1, 0});
  expect_near(single_arc("G0 X1\nG2 X0 Y1 R-1 F60\n").centre, {0, 0, 0});
  // A half circle: R equals half the chord.
  expect_near(single_arc("G0 X0\nG2 X10 R5 F60\n").centre, {5, 0, 0});
}

TEST(Arc, FullCircleWithTurns) {
  ArcMove a = single_arc("G0 X1 Y0\nG2 X1 Y0 I-1 P3 F60\n");
  expect_near(a.start, a.end);
  expect_near(a.centre, {0, 0, 0});
  EXPECT_EQ(a.extra_turns, 2);
  ArcMove b = single_arc("G0 X1 Y0\nG2 I-1 F60\n");  // no axis words: ends where it starts
  expect_near(b.end, {1, 0, 0});
}

TEST(Arc, HelixRisesAlongTheNormal) {
  ArcMove a = single_arc("G0 X1 Y0 Z0\nG3 X0 Y1 Z5 I-1 F60\n");
  expect_near(a.end, {0, 1, 5});
  expect_near(a.centre, {0, 0, 0});
}

TEST(Arc, ZxPlane) {
  // G18: in-plane axes Z then X, offsets K and I, normal +Y.
  ArcMove a = single_arc("G18 G0 X0 Z1\nG3 X1 Z0 K-1 I0 F60\n");
  expect_near(a.centre, {0, 0, 0});
  expect_near(a.normal, {0, 1, 0});
}

TEST(Arc, YzPlane) {
  ArcMove a = single_arc("G19 G0 Y2 Z0\nG2 Y0 Z2 J-2 K0 X3 F60\n");
  expect_near(a.centre, {0, 0, 0});
  expect_near(a.normal, {1, 0, 0});
  expect_near(a.end, {3, 0, 2});
}

TEST(Arc, InchArcs) {
  ArcMove a = single_arc("G20 G0 X1\nG3 X0 Y1 I-1 F6\n");
  expect_near(a.centre, {0, 0, 0});
  expect_near(a.end, {0, 25.4, 0});
}

TEST(Arc, EndRadiusWithinLinuxCncToleranceIsAccepted) {
  // end radius 1.02 vs start radius 1: 0.02 mm is inside LinuxCNC's 0.028 mm.
  EXPECT_EQ(only<ArcMove>(run("G0 X1\nG3 X0 Y1.02 I-1 F60\n")).size(), 1u);
  // 0.5 mm on a 1000 mm radius is inside the 0.1 % relative tolerance.
  EXPECT_EQ(only<ArcMove>(run("G0 X1000\nG3 X0 Y1000.5 I-1000 F60\n")).size(), 1u);
}

TEST(Arc, ErrorsNameTheWord) {
  EXPECT_PROGRAM_ERROR("G0 X1\nG3 X0 Y1.1 I-1 F60\n", 2, 1,
                       "radius to the end of the arc differs from the radius to its start");
  EXPECT_PROGRAM_ERROR("G0 X0\nG2 X10 R4 F60\n", 2, 8, "arc radius 4.0000 mm is too small");
  EXPECT_PROGRAM_ERROR("G0 X1\nG2 R1 F60\n", 2, 4, "an R arc cannot be a full circle");
  EXPECT_PROGRAM_ERROR("G0 X1\nG2 X0 Y1 R1 I1 F60\n", 2, 10, "either R or a centre I J");
  EXPECT_PROGRAM_ERROR("G0 X1\nG2 X0 Y1 F60\n", 2, 1, "G2 needs a centre (I J) or a radius (R)");
  EXPECT_PROGRAM_ERROR("G0 X1\nG2 X0 Y1 I-1 K1 F60\n", 2, 14, "K1 is not a centre offset in the G17 plane");
  EXPECT_PROGRAM_ERROR("G0 X1\nG2 X0 Y1 I-1\n", 2, 1, "G2 needs a feed rate");
  EXPECT_PROGRAM_ERROR("G0 X1\nG2 X1 I-1 P0 F60\n", 2, 11, "number of arc turns");
  EXPECT_PROGRAM_ERROR("G0 X1\nG2 X1 I0 F60\n", 2, 1, "zero-radius arc: the centre is the start point");
  EXPECT_PROGRAM_ERROR("G0 X1\nG2 X0 Y0 I-1 F60\n", 2, 1, "zero-radius arc: the centre is the end point");
  // 3 mm on a 10 m radius is only 0.03 %, but more than 100 times the absolute tolerance.
  EXPECT_PROGRAM_ERROR("G0 X10000\nG3 X0 Y10003 I-10000 F60\n", 2, 1,
                       "start radius 10000.0000 mm, end radius 10003.0000 mm");
}

}  // namespace
}  // namespace nurbsd::interp
