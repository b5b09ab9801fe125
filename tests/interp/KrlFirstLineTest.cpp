// A KRL program from a line (the interpreter side of a block selection) on the KR6: the path source
// that drops the motions before line N hands out, from N on, what the whole program's source hands
// out there (the interpreter's own settings, variables and partial targets), when it starts from the
// joints where the whole program stands at N; and the lines a selection refuses, with file:line:col.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <vector>

#include "interp/ProgramSource.hpp"
#include "interp/krl/KrlLineSelection.hpp"
#include "tools/machine-file/MachineFile.hpp"

namespace nurbsd::interp::krl {
namespace {

std::string sample() {
  std::ifstream in(std::string(NURBSD_SOURCE_DIR) + "/machines/samples/kr6-sample.src");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<planner::PathItem> items(const std::string& text, const ProgramMachine& machine) {
  std::istringstream in(text);
  ProgramSource source(in, "kr6-sample.src", machine, Eigen::Vector3d(500, 0, 250));
  std::vector<planner::PathItem> out;
  while (auto item = source.next()) out.push_back(std::move(*item));
  return out;
}

TEST(KrlFirstLine, FromALineTheSourceHandsOutWhatTheWholeProgramsSourceDoesThere) {
  const kinematics::MachineKinematics robot =
      machine::load_machine_kinematics(std::string(NURBSD_SOURCE_DIR) + "/machines/kr6r900.toml");
  const InterpreterSettings settings;
  const planner::MotionLimits limits{1e-3, 0.01, 250.0, 1000.0, 20000.0, {}};
  const std::vector<planner::PathItem> whole = items(sample(), {&settings, &robot, limits, {}});
  // Line 14 starts where the PTP of line 10 ends.
  kinematics::JointVector at_14;
  for (const auto& item : whole)
    if (item.line == 10 && item.joint_move) at_14 = item.joint_move->target;
  ASSERT_EQ(at_14.size(), 6);
  const std::vector<planner::PathItem> from = items(sample(), {&settings, &robot, limits, at_14, 14});
  std::vector<const planner::PathItem*> expected;
  for (const auto& item : whole)
    if (item.line >= 14) expected.push_back(&item);
  ASSERT_EQ(from.size(), expected.size());
  ASSERT_GE(from.size(), 5u);  // LIN, CIRC, WAIT, SPLINE pieces, LIN, PTP
  for (std::size_t i = 0; i < from.size(); ++i) {
    const planner::PathItem& a = from[i];
    const planner::PathItem& b = *expected[i];
    SCOPED_TRACE(testing::Message() << "item " << i << " of line " << b.line);
    EXPECT_EQ(a.line, b.line);
    EXPECT_EQ(a.feed_mm_s, b.feed_mm_s);  // $VEL.CP of line 11
    EXPECT_EQ(a.max_orientation_speed_rad_s, b.max_orientation_speed_rad_s);  // $VEL.ORI1 of line 12
    EXPECT_EQ(a.blend_tolerance_mm, b.blend_tolerance_mm);
    EXPECT_EQ(a.stop_s, b.stop_s);
    EXPECT_LT((a.offset_mm - b.offset_mm).norm(), 1e-12);  // $BASE of line 7
    ASSERT_EQ(bool(a.curve), bool(b.curve));
    if (!a.curve) continue;
    EXPECT_LT((a.curve->point(a.curve->u_begin()) - b.curve->point(b.curve->u_begin())).norm(), 1e-9);
    EXPECT_LT((a.curve->point(a.curve->u_end()) - b.curve->point(b.curve->u_end())).norm(), 1e-9);
    ASSERT_EQ(bool(a.joint_move), bool(b.joint_move));
    if (a.joint_move) EXPECT_LT((a.joint_move->target - b.joint_move->target).cwiseAbs().maxCoeff(), 1e-12);
    ASSERT_EQ(bool(a.orientation), bool(b.orientation));
    if (!a.orientation) continue;
    const auto d = a.curve->derivatives(a.curve->u_end(), 3);
    EXPECT_LT(a.orientation->orientation(1.0, d).angularDistance(b.orientation->orientation(1.0, d)), 1e-9);
  }
}

TEST(KrlFirstLine, TheSelectionRefusesLinesInsideAMultiLineMotionAndOutsideTheMotions) {
  const std::string text =
      "DEF n()\n"
      "  $VEL.CP = 0.1\n"
      "  PTP {X 500, Y 0, Z 250, A 0, B 90, C 0}\n"
      "  NURBS DEGREE 1\n"
      "    NCP {X 500, Y 0, Z 250}\n"
      "    NCP {X 520, Y 0, Z 250}\n"
      "    KNOTS 0, 0, 1, 1\n"
      "  ENDNURBS\n"
      "  WAIT SEC 0.5\n"
      "END\n";
  EXPECT_EQ(select_krl_line(text, "n.src", 6).error,
            "n.src:6:5: error: start at line 6: it is inside the NURBS of lines 4 to 8, which runs as one motion: start at "
            "line 4");
  EXPECT_EQ(select_krl_line(text, "n.src", 8).error,
            "n.src:8:3: error: start at line 8: it is inside the NURBS of lines 4 to 8, which runs as one motion: start at "
            "line 4");
  EXPECT_TRUE(select_krl_line(text, "n.src", 4).ok());
  EXPECT_TRUE(select_krl_line(text, "n.src", 9).ok());
  EXPECT_EQ(select_krl_line(text, "n.src", 3).error,
            "n.src:3:3: error: start at line 3: no motion before it (the first is at line 3): a plain start does the same");
  EXPECT_EQ(select_krl_line(text, "n.src", 10).error,
            "n.src:10:1: error: start at line 10: no motion from it on (the last begins at line 9)");
  EXPECT_EQ(select_krl_line("DEF e()\nEND\n", "e.src", 2).error, "e.src:2:1: error: start at line 2: the program has no motion");
  EXPECT_EQ(select_krl_line(text, "n.src", 0).error, "n.src: start at line 0: the program has lines 1 to 10");
  // A program the interpreter refuses is its error, as at LOAD.
  EXPECT_THROW(select_krl_line("DEF b()\n  $OUT[1] = TRUE\nEND\n", "b.src", 2), ProgramError);
}

}  // namespace
}  // namespace nurbsd::interp::krl
