// The same curve written as Fanuc G06.2 and as the KRL NURBS extension: the same Nurbs, and the same
// setpoints cycle by cycle through one arc-length table, profile and interpolator each.

#include <gtest/gtest.h>

#include <sstream>

#include "RunProgram.hpp"
#include "interp/krl/KrlInterpreter.hpp"
#include "planner/trajectory/BlockInterpolator.hpp"
#include "planner/geometry/Nurbs.hpp"
#include "planner/lookahead/TrapezoidalProfile.hpp"

namespace nurbsd::interp {
namespace {

std::vector<Eigen::Vector3d> setpoints(const planner::Nurbs& curve) {
  const planner::ArcLengthTable table(curve);
  planner::TrapezoidalProfile profile;
  EXPECT_TRUE(planner::TrapezoidalProfile::calculate({table.length(), 0, 0, {100.0, 1000.0, 0.0}}, profile).ok());
  planner::BlockInterpolator interpolator(table, profile, {1e-3, 0.0, {}});
  std::vector<Eigen::Vector3d> out;
  while (!interpolator.done()) out.push_back(interpolator.next().point);
  return out;
}

TEST(KrlNurbsMatchesGcode, SameCurveSameSetpoints) {
  const auto gcode = test::only<NurbsMove>(test::run(
      "G0 X0 Y0 Z0\nG1 F600\nG06.2 P3 K0 X0 Y0 Z0 R1\nK0 X10 Y0 R2\nK0 X10 Y10\nK1 X20 Z5\nK2\nK2\nK2\n"));
  ASSERT_EQ(gcode.size(), 1u);
  std::istringstream krl_text(
      "DEF same()\n"
      "  PTP {X 0, Y 0, Z 0, A 0, B 180, C 0}\n"
      "  $VEL.CP = 0.01\n"
      "  NURBS DEGREE 2\n"
      "    NCP {X 0, Y 0, Z 0}\n"
      "    NCP {X 10, Y 0, Z 0} W 2\n"
      "    NCP {X 10, Y 10, Z 0}\n"
      "    NCP {X 20, Y 10, Z 5}\n"
      "    KNOTS 0, 0, 0, 1, 2, 2, 2\n"
      "  ENDNURBS\n"
      "END\n");
  krl::KrlInterpreter krl(krl_text, "same.src");
  krl.next_block();  // the PTP
  const auto block = krl.next_block();
  ASSERT_TRUE(block);
  const auto& k = std::get<krl::NurbsPoseMove>(block->payload);

  const planner::Nurbs from_gcode(gcode[0].order - 1, gcode[0].control_points, gcode[0].weights, gcode[0].knots);
  const planner::Nurbs from_krl(k.degree, k.control_points, k.weights, k.knots);
  EXPECT_EQ(from_krl.degree(), from_gcode.degree());
  EXPECT_EQ(from_krl.knots(), from_gcode.knots());
  EXPECT_EQ(from_krl.weights(), from_gcode.weights());
  ASSERT_EQ(from_krl.points().size(), from_gcode.points().size());
  for (std::size_t i = 0; i < from_krl.points().size(); ++i) EXPECT_EQ(from_krl.points()[i], from_gcode.points()[i]);

  const auto a = setpoints(from_gcode);
  const auto b = setpoints(from_krl);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(a.size(), 100u);
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]) << "cycle " << i;
}

}  // namespace
}  // namespace nurbsd::interp
