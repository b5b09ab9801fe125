// Coordinate systems, G92/G52, G53, G28/G30, G10 and the tool table: every machine position
// worked out by hand from the offsets (machine = Rz (program + G92) + origin + tool).

#include <gtest/gtest.h>

#include <cmath>

#include "RunProgram.hpp"

namespace nurbsd::interp {
namespace {

using Eigen::Vector3d;
using test::run;

// Machine positions of every straight move.
std::vector<Vector3d> machine_ends(const std::string& program, const InterpreterSettings& s = {}) {
  std::vector<Vector3d> out;
  for (const MotionBlock& b : run(program, s)) {
    const Vector3d shift = b.modal.work_offset_mm + b.modal.tool_offset_mm;
    if (const auto* r = std::get_if<RapidMove>(&b.payload)) out.push_back(r->end + shift);
    if (const auto* l = std::get_if<LinearMove>(&b.payload)) out.push_back(l->end + shift);
  }
  return out;
}

void expect_near(const Vector3d& a, const Vector3d& b) { EXPECT_LT((a - b).norm(), 1e-9) << a.transpose() << " vs " << b.transpose(); }

TEST(Offsets, G92MakesTheCurrentPositionReadTheGivenCoordinates) {
  auto ends = machine_ends("G0 X10 Y10\nG92 X0 Y0\nG0 X5\nG92.2\nG0 X5\nG92.3\nG0 X1\nG92.1\nG0 X1\n");
  ASSERT_EQ(ends.size(), 5u);
  expect_near(ends[1], Vector3d(15, 10, 0));  // program X5 is machine X15 with G92 at X10
  expect_near(ends[2], Vector3d(5, 10, 0));   // suspended
  expect_near(ends[3], Vector3d(11, 10, 0));  // restored
  expect_near(ends[4], Vector3d(1, 10, 0));   // cleared
}

TEST(Offsets, G52ShiftsTheOriginByTheGivenAmount) {
  InterpreterSettings s;
  s.work_offsets[54] = Vector3d(100, 0, 0);
  auto ends = machine_ends("G52 X5 Y-2\nG0 X0 Y0\nG52 X0 Y0\nG0 X0 Y0\n", s);
  ASSERT_EQ(ends.size(), 2u);
  expect_near(ends[0], Vector3d(105, -2, 0));
  expect_near(ends[1], Vector3d(100, 0, 0));
}

TEST(Offsets, G53MovesInMachineCoordinatesWhateverTheOffsets) {
  InterpreterSettings s;
  s.work_offsets[54] = Vector3d(100, 50, -20);
  s.tools.set(1, Tool{Vector3d(0, 0, 40), 6});
  auto ends = machine_ends("T1 M6 G43 H1\nG92 X1\nG0 X0 Y0 Z0\nG53 G0 Z0\nG53 X7\n", s);
  ASSERT_EQ(ends.size(), 3u);
  // Program 0 0 0: G92 at X1 shifts the program by -1 (the tool stood at machine X100).
  expect_near(ends[0], Vector3d(99, 50, 20));
  expect_near(ends[1], Vector3d(99, 50, 0));
  expect_near(ends[2], Vector3d(7, 50, 0));
  EXPECT_PROGRAM_ERROR("G91 G53 G0 X0\n", 1, 5, "G53 takes absolute machine coordinates");
}

TEST(Offsets, G28GoesThroughTheIntermediatePointToTheStoredHome) {
  InterpreterSettings s;
  s.work_offsets[54] = Vector3d(100, 100, -50);
  s.g28_home_mm = Vector3d(300, 300, -10);
  s.g30_home_mm = Vector3d(10, 20, -5);
  auto ends = machine_ends("G0 X1 Y2 Z3\nG28 G91 Z0\nG90 G28\nG30 X5\nG0 X0 Y0 Z0\nG28.1\nG28\n", s);
  ASSERT_EQ(ends.size(), 8u);
  expect_near(ends[1], Vector3d(101, 102, -47));  // the intermediate point: where it was
  expect_near(ends[2], Vector3d(101, 102, -10));  // only Z goes home
  expect_near(ends[3], Vector3d(300, 300, -10));  // every axis
  expect_near(ends[4], Vector3d(105, 300, -10));  // G30 X5: through program X5
  expect_near(ends[5], Vector3d(10, 300, -10));   // then X to G30's home only
  expect_near(ends[7], Vector3d(100, 100, -50));  // G28.1 stored this point; G28 goes back to it
}

TEST(Offsets, G10L2SetsAnOriginAndRotationL20MakesThePositionRead) {
  // Rotated 90 degrees about G54's origin at X10: program X1 is machine Y+1 from it.
  auto ends = machine_ends("G10 L2 P1 X10 R90\nG0 X1 Y0\nG10 L20 P1 X0 Y0\nG0 X0 Y1\n");
  ASSERT_EQ(ends.size(), 2u);
  expect_near(ends[0], Vector3d(10, 1, 0));
  // L20: program 0 0 is now machine 10 1; program Y1 points along machine -X.
  expect_near(ends[1], Vector3d(9, 1, 0));
}

TEST(Offsets, OffsetsAreInTheirParameters) {
  auto blocks = run("G20\nG10 L2 P2 X1 Y2\nG55\nG0 X0\n#1 = #5241\n#2 = #5220\n#3 = #5420\nG0 X#1 Y#2 Z#3\n");
  const Vector3d shift = blocks.back().modal.work_offset_mm;
  const Vector3d end = std::get<RapidMove>(blocks.back().payload).end + shift;
  // #5241 holds G55's X in mm (25.4), #5220 the system (2), #5420 the position in inches (0).
  expect_near(end, Vector3d(25.4 * 25.4 + 25.4, 2 * 25.4 + 50.8, 0));
}

TEST(Offsets, G10L1AndL10SetTheToolTable) {
  auto ends = machine_ends("G0 Z10\nG10 L1 P3 Z30 R2\nT3 M6 G43\nG0 Z0\nG10 L10 P4 Z0\nT4 M6 G43 H4\nG0 Z0\n");
  ASSERT_EQ(ends.size(), 3u);
  expect_near(ends[1], Vector3d(0, 0, 30));
  // L10: tool 4's length makes the current machine Z30 read Z0.
  expect_near(ends[2], Vector3d(0, 0, 30));
  EXPECT_PROGRAM_ERROR("G43 H9\n", 1, 5, "tool 9 is not in the machine's tool table");
}

TEST(Offsets, G43DotOneTakesTheLengthFromTheProgram) {
  auto ends = machine_ends("G43.1 Z12.5\nG0 Z0\nG49\nG0 Z0\n");
  ASSERT_EQ(ends.size(), 2u);
  expect_near(ends[0], Vector3d(0, 0, 12.5));
  expect_near(ends[1], Vector3d(0, 0, 0));
}

}  // namespace
}  // namespace nurbsd::interp
