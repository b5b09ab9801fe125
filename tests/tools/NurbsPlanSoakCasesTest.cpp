// Programs the limits property's long run (tools/plan-limits-soak 1000 20261222) cut down from its
// failures, each at the cycle rate it failed at, planned by nurbs-plan and measured from its CSV against
// the machine file (CsvJointLimits.hpp: differences of the setpoints, not nurbs-plan's own meter):
//  - kinks closer together than the three cycles of travel that one third difference spans (a short
//    line from rest, CAM chords without fitting): each axis's jerk broke 2x to 53x its limit;
//  - a G2 quarter turn whose end lies 2.5 mm from its start ran as a full circle and jumped to the next move;
//  - a stop at 40 Hz left between two setpoints (the corner cut by 0.0138 mm, tolerance 0.005);
//  - the KR6 at a 1 % override: a plan of 147 s that must end where the program does.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "CsvJointLimits.hpp"

namespace nurbsd::test {
namespace {

Plan plan_at(const std::string& name, const std::string& text, const std::string& machine, double hz, const std::string& options) {
  char rate[64];
  std::snprintf(rate, sizeof rate, "--cycle-hz %.17g ", hz);
  return plan(name, text, machine, rate + options);
}

struct Kinks {
  const char* name;
  double hz;
  const char* program;
};

// Each broke an axis's jerk (the ratio in the comment) on main before the kinks shared the jerk budget.
const Kinks kinks[] = {
    // X jerk 2.2x: a 0.3 mm line from rest into a 2 mm one, 4 degrees apart.
    {"short-from-rest", 365.074, "G21 G90 G17 G54 G64\nG1 F12909\nG1 X0.228 Y-0.192 Z0.000\nG1 X1.712 Y-1.656 Z0.000\nM2\n"},
    // Y jerk 3.8x: a 0.09 mm line, a 2.4 mm one, then a NURBS.
    {"short-into-nurbs", 1002.631,
     "G21 G90 G17 G54 G64\nG1 F5971\nG1 X0.089 Y0.008 Z0.000\nG1 X2.480 Y0.303 Z0.000\n"
     "G06.2 P3 K0.0000 X2.4800 Y0.3030 Z0.0000 R1.000\nK0.0000 X-25.4679 Y30.7834 Z-0.8158 R1.272\n"
     "K0.0000 X-28.5331 Y46.1445 Z-4.6669 R0.635\nK1.0000\nK1.0000\nK1.0000\nM2\n"},
    // Y jerk 4.5x: two 0.07 mm lines at 2.8 kHz between long moves.
    {"two-short-lines", 2768.230,
     "G21 G90 G17 G54 G64\nG1 F12280\nG1 X35.4268 Y51.0432 Z-0.8382\nG1 X35.474 Y50.993 Z-0.838\n"
     "G1 X35.520 Y50.942 Z-0.838\nG1 X47.5843 Y124.3984 Z-0.8380\n"
     "G06.2 P3 K0.0000 X47.5843 Y124.3984 Z-0.8380 R1.000\nK0.0000 X67.8322 Y147.9934 Z-4.9267 R1.764\n"
     "K0.0000 X103.8438 Y112.4113 Z-7.6217 R1.202\nK1.0000\nK1.0000\nK1.0000\nM2\n"},
    // X jerk 16x: a 0.2 mm line between a 75 mm and a 130 mm one.
    {"short-between-long", 1147.233,
     "G21 G90 G17 G54 G64\nG1 F14292\nG1 X0.6061 Y-74.6837 Z0.0000\nG1 X0.660 Y-74.892 Z0.000\n"
     "G1 X49.9014 Y-195.7933 Z5.9049\nG06.2 P4 K0.0000 X49.9014 Y-195.7933 Z5.9049 R1.000\n"
     "K0.0000 X73.6024 Y-200.0000 Z6.4351 R1.184\nK0.0000 X69.4121 Y-200.0000 Z4.9470 R1.562\n"
     "K0.0000 X36.9032 Y-172.6096 Z3.5624 R1.000\nK1.0000\nK1.0000\nK1.0000\nK1.0000\nM2\n"},
};

TEST(NurbsPlanSoakCases, KinksCloserThanOneDifferenceKeepEveryAxisJerk) {
  for (const Kinks& k : kinks) {
    const Plan p = plan_at(std::string(k.name) + ".ngc", k.program, NURBSD_GANTRY_TOML, k.hz, "--fit-tolerance 0");
    EXPECT_EQ(p.run.status, 0) << k.name << ": " << p.run.out;
    expect_within_limits(p, 1.0 / k.hz, k.name);
  }
}

// 0.1 mm chords around a 20 mm circle, rounded to 1e-3 mm as CAM posts write them, not fitted: at 1 kHz
// and up to 200 mm/s, one to three kinks fall in every third difference (X jerk 22x before).
TEST(NurbsPlanSoakCases, UnfittedCamChordsKeepEveryAxisJerk) {
  std::string program = "G21 G90 G17 G54 G64\nG1 F12000\nG1 X20 Y0 Z0\n";
  for (int i = 1; i < 300; ++i) {
    const double a = i * 0.1 / 20.0;
    char block[64];
    std::snprintf(block, sizeof block, "G1 X%.3f Y%.3f Z0\n", 20.0 * std::cos(a), 20.0 * std::sin(a));
    program += block;
  }
  program += "M2\n";
  const Plan p = plan_at("cam-chords.ngc", program, NURBSD_GANTRY_TOML, 1000.0, "--fit-tolerance 0");
  EXPECT_EQ(p.run.status, 0) << p.run.out;
  expect_within_limits(p, 1e-3, "unfitted CAM chords");
}

// A G2 from (75.4522, 37.4648) about a centre 1.78 mm away to (74.1154, 35.3156): a quarter turn, then a
// NURBS from its end. Planned as a full circle (its end within the 2.8 mm spiral tolerance of its start),
// the setpoints jumped 2.5 mm where the NURBS began (Y jerk 2e5 times its limit).
TEST(NurbsPlanSoakCases, ArcEndingNearItsStartIsNoFullCircle) {
  const Plan p = plan_at("quarter-turn.ngc",
                         "G21 G90 G17 G54 G64\nG1 F1761\nG1 X75.4522 Y37.4648 Z8.3972\n"
                         "G2 X74.1154 Y35.3156 Z-0.7250 I-1.7343 J-0.4116\n"
                         "G06.2 P3 K0.0000 X74.1154 Y35.3156 Z-0.7250 R1.000\nK0.0000 X83.1274 Y46.0086 Z2.6428 R1.520\n"
                         "K0.0000 X52.3678 Y77.2274 Z0.2401 R1.858\nK1.0000\nK1.0000\nK1.0000\nM2\n",
                         NURBSD_GANTRY_TOML, 1718.968, "--fit-tolerance 0");
  EXPECT_EQ(p.run.status, 0) << p.run.out;
  expect_within_limits(p, 1.0 / 1718.968, "quarter turn into a NURBS");
  // The arc's length by the setpoints' path: a quarter of a 1.78 mm circle about a 9.12 mm drop, not a
  // full one (sqrt((2 pi r)^2 + 9.12^2) = 14.4 mm).
  const auto line = p.csv.col("line"), x = p.csv.col("x"), y = p.csv.col("y"), z = p.csv.col("z");
  double length = 0.0;
  for (std::size_t i = 1; i < line.size(); ++i)
    if (line[i] == 4) length += std::hypot(x[i] - x[i - 1], y[i] - y[i - 1], z[i] - z[i - 1]);
  const double quarter = std::hypot(1.78248 * 1.5791, 9.1222);
  EXPECT_NEAR(length, quarter, 0.05);
}

// A 125 degree corner at 40.281 Hz is a stop (slower than one cycle of path acceleration), and a true one:
// a setpoint at rest on the corner. The stop's piece, which fits its length only a hair above 0 (9e-15
// mm/s), was left at once, between two setpoints: the chord between them cut the corner by 0.0138 mm.
TEST(NurbsPlanSoakCases, StopAtLowCycleRateHasASetpointOnTheCorner) {
  const double hz = 40.281;
  const Plan p = plan_at("corner-40hz.ngc", "G21 G90 G17 G54 G64\nG1 F1696\nG1 X2.347 Y-12.839 Z0.016\nG1 X0.696 Y-12.095 Z0.016\nM2\n",
                         NURBSD_GANTRY_TOML, hz, "--fit-tolerance 0");
  EXPECT_EQ(p.run.status, 0) << p.run.out;
  expect_within_limits(p, 1.0 / hz, "corner at 40 Hz");
  const auto x = p.csv.col("x"), y = p.csv.col("y");
  double nearest = 1e300;
  for (std::size_t i = 0; i < x.size(); ++i) nearest = std::min(nearest, std::hypot(x[i] - 2.347, y[i] + 12.839));
  EXPECT_LE(nearest, 1e-6) << "no setpoint on the corner";
}

// The KR6 at 1 % from 1.4 s on: the rest of the G3 (about 160 mm) at 1.13 mm/s. The plan ends, at rest on the program's
// end, and never runs faster than the feed at 1 % once it has slowed down.
TEST(NurbsPlanSoakCases, Kr6AtOnePercentOverrideEndsWhereTheProgramDoes) {
  const double hz = 1741.875;
  const Plan p = plan_at("one-percent.ngc",
                         "G21 G90 G17 G54 G64\nG1 F6771\nG1 X14.1621 Y45.3449 Z-12.4200\n"
                         "G3 X56.5314 Y-15.2279 Z-12.4200 I-8.4436 J-51.0107\nM2\n",
                         NURBSD_KR6_TOML, hz, "--override-at 1.407:0.01");
  ASSERT_EQ(p.run.status, 0) << p.run.out;
  expect_within_limits(p, 1.0 / hz, "KR6 at 1 %");
  const auto t = p.csv.col("t"), x = p.csv.col("x"), y = p.csv.col("y"), z = p.csv.col("z");
  ASSERT_GT(t.size(), 3u);
  const std::size_t n = t.size() - 1;
  EXPECT_NEAR(x[n], 56.5314, 1e-6);
  EXPECT_NEAR(y[n], -15.2279, 1e-6);
  EXPECT_NEAR(z[n], -12.42, 1e-6);
  EXPECT_LT(std::hypot(x[n] - x[n - 1], y[n] - y[n - 1], z[n] - z[n - 1]), 1e-6) << "not at rest at the end";
  const double slow = 6771.0 / 60.0 * 0.01;
  double rest = 0.0, t_slow = 0.0;  // path left once slowed down, and when
  for (std::size_t i = 1; i <= n; ++i) {
    if (t[i] <= 3.0) continue;
    if (t_slow == 0.0) t_slow = t[i - 1];
    const double step = std::hypot(x[i] - x[i - 1], y[i] - y[i - 1], z[i] - z[i - 1]);
    rest += step;
    ASSERT_LE(step * hz, slow * (1 + 1e-6) + 1e-5) << "at t = " << t[i];
  }
  // What is left at 1.13 mm/s, and a final stop: neither cut short nor stalled (about 140 s).
  EXPECT_GT(rest, 100.0);
  EXPECT_GE(t[n] - t_slow, rest / slow);
  EXPECT_LE(t[n] - t_slow, rest / slow + 1.0);
}

}  // namespace
}  // namespace nurbsd::test
