// Moves, modal state, units, offsets and events, against values worked out by hand.

#include "interp/GcodeInterpreter.hpp"

#include <gtest/gtest.h>

#include "RunProgram.hpp"

namespace nurbsd::interp {
namespace {

using test::only;
using test::run;
using Eigen::Vector3d;

TEST(GcodeInterpreter, RapidAndLinearMovesKeepUnprogrammedAxes) {
  auto blocks = run("G0 X1 Y2 Z3\nG1 X4 F600\nY5\n");
  ASSERT_EQ(blocks.size(), 3u);
  EXPECT_EQ(std::get<RapidMove>(blocks[0].payload).end, Vector3d(1, 2, 3));
  EXPECT_EQ(std::get<LinearMove>(blocks[1].payload).end, Vector3d(4, 2, 3));
  EXPECT_EQ(std::get<LinearMove>(blocks[2].payload).end, Vector3d(4, 5, 3));  // G1 stays modal
  EXPECT_DOUBLE_EQ(blocks[1].modal.feed_mm_s, 10.0);                          // 600 mm/min
  EXPECT_EQ(blocks[2].source.line, 3);
  EXPECT_EQ(blocks[2].source.column, 1);
  EXPECT_EQ(blocks[1].source.column, 1);
  EXPECT_EQ(blocks[1].source.file_name(), "test.ngc");
}

TEST(GcodeInterpreter, MovesStartAtTheConfiguredPosition) {
  InterpreterSettings s;
  s.start_mm = Vector3d(10, 20, 30);
  auto moves = only<LinearMove>(run("G91 G1 X1 F60\n", s));
  ASSERT_EQ(moves.size(), 1u);
  EXPECT_EQ(moves[0].end, Vector3d(11, 20, 30));
}

TEST(GcodeInterpreter, IncrementalMovesAddToThePosition) {
  auto moves = only<LinearMove>(run("G1 F60 X1 Y1\nG91 X2 Y-3\nZ0.5\nG90 X0\n"));
  ASSERT_EQ(moves.size(), 4u);
  EXPECT_EQ(moves[1].end, Vector3d(3, -2, 0));
  EXPECT_EQ(moves[2].end, Vector3d(3, -2, 0.5));
  EXPECT_EQ(moves[3].end, Vector3d(0, -2, 0.5));
}

TEST(GcodeInterpreter, InchProgramsBecomeMillimetres) {
  auto blocks = run("G20 G64 P0.001\nG1 X1 Y-2 F60\nG21 X1\n");
  ASSERT_EQ(blocks.size(), 2u);
  EXPECT_EQ(std::get<LinearMove>(blocks[0].payload).end, Vector3d(25.4, -50.8, 0));
  EXPECT_DOUBLE_EQ(blocks[0].modal.feed_mm_s, 25.4);  // 60 in/min = 1 in/s
  EXPECT_TRUE(blocks[0].modal.program_in_inches);
  ASSERT_TRUE(blocks[0].modal.blend_tolerance_mm);
  EXPECT_DOUBLE_EQ(*blocks[0].modal.blend_tolerance_mm, 0.0254);
  // F is read in the units in force when the move runs: 60 mm/min now.
  EXPECT_EQ(std::get<LinearMove>(blocks[1].payload).end, Vector3d(1, -50.8, 0));
  EXPECT_DOUBLE_EQ(blocks[1].modal.feed_mm_s, 1.0);
}

TEST(GcodeInterpreter, PathControlAndPlaneAreCarriedInEveryBlock) {
  auto blocks = run("G1 X1 F60\nG61 G18 X2\nG64 P0.02 X3\nG64 X4\n");
  ASSERT_EQ(blocks.size(), 4u);
  EXPECT_EQ(blocks[0].modal.path_mode, PathMode::blend);
  EXPECT_EQ(blocks[0].modal.plane, Plane::xy);
  EXPECT_EQ(blocks[1].modal.path_mode, PathMode::exact_stop);
  EXPECT_EQ(blocks[1].modal.plane, Plane::zx);
  EXPECT_EQ(blocks[2].modal.path_mode, PathMode::blend);
  EXPECT_DOUBLE_EQ(blocks[2].modal.blend_tolerance_mm.value(), 0.02);
  EXPECT_FALSE(blocks[3].modal.blend_tolerance_mm);
}

TEST(GcodeInterpreter, WorkOffsetsKeepTheMachineStill) {
  InterpreterSettings s;
  s.work_offsets[54] = Vector3d(100, 0, 0);
  s.work_offsets[55] = Vector3d(0, 200, 0);
  auto blocks = run("G0 X1\nG55\nG91 G0 X1\nG90 G0 X0\n", s);
  ASSERT_EQ(blocks.size(), 3u);
  EXPECT_EQ(std::get<RapidMove>(blocks[0].payload).end, Vector3d(1, 0, 0));
  EXPECT_EQ(blocks[0].modal.work_offset_mm, Vector3d(100, 0, 0));
  // Machine X101 Y0 is program X101 Y-200 in G55; one more X step from there.
  EXPECT_EQ(std::get<RapidMove>(blocks[1].payload).end, Vector3d(102, -200, 0));
  EXPECT_EQ(blocks[1].modal.work_offset_code, 55);
  EXPECT_EQ(blocks[1].modal.work_offset_mm, Vector3d(0, 200, 0));
  EXPECT_EQ(std::get<RapidMove>(blocks[2].payload).end, Vector3d(0, -200, 0));
}

TEST(GcodeInterpreter, ToolLengthOffsetFromTheToolTable) {
  InterpreterSettings s;
  s.tools.set(1, Tool{Vector3d(0, 0, 50), 6});
  s.tools.set(2, Tool{Vector3d(0, 0, 20), 3});
  s.start_mm = Vector3d(0, 0, 100);
  auto blocks = run("G43 H1\nG91 G0 Z0\nT2 M6\nG43\nG0 Z0\nG49 G0 Z0\n", s);
  auto moves = only<RapidMove>(blocks);
  ASSERT_EQ(moves.size(), 3u);
  EXPECT_EQ(moves[0].end, Vector3d(0, 0, 50));  // machine Z100 is program Z50 with a 50 mm tool
  EXPECT_EQ(moves[1].end, Vector3d(0, 0, 80));  // tool 2 via the loaded tool
  EXPECT_EQ(moves[2].end, Vector3d(0, 0, 100));
  const MotionBlock& first = blocks[0];
  EXPECT_EQ(first.modal.tool_offset_mm, Vector3d(0, 0, 50));
  // machine = program + offsets stays the same throughout
  EXPECT_EQ(moves[0].end + first.modal.tool_offset_mm, Vector3d(0, 0, 100));
}

TEST(GcodeInterpreter, EventsComeInRs274Order) {
  auto blocks = run("M8 M3 T2 S200 G96 M6 F100\nM7 M8\nM5 M9\nG97\nM0\nM1\nM30\nG1 X1\n");
  std::vector<std::pair<EventKind, double>> events;
  for (const auto& e : only<MachineEvent>(blocks)) events.emplace_back(e.kind, e.value);
  std::vector<std::pair<EventKind, double>> expected = {
      {EventKind::constant_surface_speed, 0}, {EventKind::spindle_speed, 200},
      {EventKind::tool_select, 2},           {EventKind::tool_change, 2},
      {EventKind::spindle_clockwise, 0},     {EventKind::coolant_flood, 0},
      {EventKind::coolant_mist, 0},          {EventKind::coolant_flood, 0},
      {EventKind::spindle_stop, 0},          {EventKind::coolant_off, 0},
      {EventKind::constant_rpm, 0},          {EventKind::pause, 0},
      {EventKind::optional_pause, 1},        {EventKind::program_end, 30},
  };
  EXPECT_EQ(events, expected);
  EXPECT_EQ(blocks.size(), expected.size());  // nothing after M30 is read
  EXPECT_EQ(blocks[3].source.column, 19);     // M6
}

TEST(GcodeInterpreter, ProgramEndsAtM2AndLaterLinesAreNotRead) {
  auto blocks = run("G0 X1\nM2\nthis is not G-code\n");
  ASSERT_EQ(blocks.size(), 2u);
  EXPECT_EQ(std::get<MachineEvent>(blocks[1].payload).kind, EventKind::program_end);
}

TEST(GcodeInterpreter, PercentDelimitsTheProgram) {
  auto blocks = run("\n%\nG0 X1\n%\nnot read\n");
  ASSERT_EQ(blocks.size(), 1u);
  EXPECT_EQ(std::get<RapidMove>(blocks[0].payload).end, Vector3d(1, 0, 0));
}

TEST(GcodeInterpreter, Dwell) {
  auto blocks = run("G4 P1.5\n");
  ASSERT_EQ(blocks.size(), 1u);
  EXPECT_EQ(std::get<Dwell>(blocks[0].payload).seconds, 1.5);
}

TEST(GcodeInterpreter, CamSafetyLineIsAccepted) {
  auto blocks = run("G17 G21 G40 G49 G54 G80 G90 G91.1 G94 G97 G64\nG21 G40 G54 G90 G94\n");
  ASSERT_EQ(blocks.size(), 1u);  // only G97 is passed on
  EXPECT_EQ(std::get<MachineEvent>(blocks[0].payload).kind, EventKind::constant_rpm);
}

TEST(GcodeInterpreter, G6_2AndG06_2AreOneCode) {
  auto a = only<NurbsMove>(run("G1 F60\nG6.2 P2 K0 X0\nK0 X1\nK1\nK1\n"));
  auto b = only<NurbsMove>(run("G1 F60\nG06.2 P2 K0 X0\nK0 X1\nK1\nK1\n"));
  ASSERT_EQ(a.size(), 1u);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(a[0].knots, b[0].knots);
  EXPECT_EQ(a[0].control_points, b[0].control_points);
}

TEST(GcodeInterpreter, ParametersFeedWordsAndTakeEffectAfterTheirLine) {
  auto blocks = run("#10=290\n#1=1\n#1=5 G1 X#1 F#10\nY#1\nZ[#1*2+0.5]\n");
  auto moves = only<LinearMove>(blocks);
  ASSERT_EQ(moves.size(), 3u);
  EXPECT_EQ(moves[0].end, Vector3d(1, 0, 0));
  EXPECT_EQ(moves[1].end, Vector3d(1, 5, 0));
  EXPECT_EQ(moves[2].end, Vector3d(1, 5, 10.5));
  EXPECT_DOUBLE_EQ(blocks[0].modal.feed_mm_s, 290.0 / 60.0);
}

TEST(GcodeInterpreter, BlockDeleteSkipsLines) {
  EXPECT_EQ(run("/G0 X1\nG0 X2\n").size(), 1u);
  InterpreterSettings off;
  off.block_delete = false;
  EXPECT_EQ(run("/G0 X1\nG0 X2\n", off).size(), 2u);
}

}  // namespace
}  // namespace nurbsd::interp
