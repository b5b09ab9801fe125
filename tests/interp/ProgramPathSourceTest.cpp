// What the planner is told of a block's corner: G64 P's tolerance (in mm, from inches too), the
// machine's for G64 without P, and none under G61.

#include <gtest/gtest.h>

#include <sstream>

#include "interp/ProgramPathSource.hpp"

namespace nurbsd::interp {
namespace {

std::vector<planner::PathItem> items(const std::string& program, double machine_blend_mm) {
  std::istringstream in(program);
  InterpreterSettings settings;
  settings.blend_tolerance_mm = machine_blend_mm;
  GcodeInterpreter interpreter(in, "blend.ngc", settings);
  ProgramPathSource source(interpreter, Eigen::Vector3d::Zero());
  std::vector<planner::PathItem> out;
  while (std::optional<planner::PathItem> item = source.next()) out.push_back(std::move(*item));
  return out;
}

TEST(ProgramPathSource, BlendToleranceFromG64POrTheMachine) {
  const auto moves = items("G21 G90 G1 X10 F600\nG64 P0.05 Y10\nG64 X0\nG61 Y0\nG20 G64 P0.001 X1\n", 0.007);
  ASSERT_EQ(moves.size(), 5u);
  EXPECT_DOUBLE_EQ(moves[0].blend_tolerance_mm, 0.007);  // a program starts in G64, without P
  EXPECT_DOUBLE_EQ(moves[1].blend_tolerance_mm, 0.05);
  EXPECT_DOUBLE_EQ(moves[2].blend_tolerance_mm, 0.007);
  EXPECT_DOUBLE_EQ(moves[3].blend_tolerance_mm, 0.0);
  EXPECT_TRUE(moves[3].exact_stop);
  EXPECT_DOUBLE_EQ(moves[4].blend_tolerance_mm, 0.0254);
  EXPECT_EQ(moves[1].line, 2);
}

}  // namespace
}  // namespace nurbsd::interp
