// The four places issue #13 found where the setpoints broke a limit that the continuous-time plan
// kept, measured from nurbs-plan's CSV as a scope on the drives would: first, second and third
// differences of consecutive setpoints at the cycle period, per joint (a robot's) and per motor (a
// gantry's), against the machine file's limits; and the chord between setpoints around a corner.
//  - KR6, KRL #VAR: a tangent join where the tool's turn rate steps (joint A6's speed jumped).
//  - KR6, x_tangent_pose: G1 into a tangent G2 (the turn rate steps from 0 to v k).
//  - gantry at 33.3 Hz: a G0 into the paper's G06.2 circle at a right angle (the corner was cut).
//  - gantry at 1 kHz: a G61 square (two corners passed at a^2/j instead of stopped).
// And one the limits property found (tools/plan-limits-soak 1000 5550000, seed 5550723): a corner inside one
// NURBS block, a quadratic's double knot (or a G5.2's repeated control point), passed at full feed.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "CsvJointLimits.hpp"

namespace nurbsd::test {
namespace {

double distance_to_segment(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double l2 = ab.squaredNorm();
  const double f = l2 > 0 ? std::clamp((x - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (a + f * ab - x).norm();
}

// How far the corner point is from the polyline of the setpoints before t_end (program coordinates): the
// chord that cuts the corner; and from the nearest setpoint (0 for a true stop there).
struct CornerPass {
  double cut = 1e300, nearest = 1e300;
};

CornerPass corner_pass(const Csv& csv, const Eigen::Vector3d& corner, double t_end) {
  const auto t = csv.col("t"), x = csv.col("x"), y = csv.col("y"), z = csv.col("z");
  CornerPass pass;
  for (std::size_t i = 0; i < x.size() && t[i] < t_end; ++i) {
    const Eigen::Vector3d p(x[i], y[i], z[i]);
    pass.nearest = std::min(pass.nearest, (p - corner).norm());
    if (i > 0) pass.cut = std::min(pass.cut, distance_to_segment(corner, {x[i - 1], y[i - 1], z[i - 1]}, p));
  }
  return pass;
}

// The shipped KR6 with its URDF found from a copy.
std::string kr6_with(const std::string& name, const std::string& from, const std::string& to) {
  std::ifstream in(NURBSD_KR6_TOML);
  std::stringstream text;
  text << in.rdbuf();
  std::string toml = text.str();
  auto replace = [&](const std::string& a, const std::string& b) {
    const std::size_t at = toml.find(a);
    if (at == std::string::npos) throw std::runtime_error("kr6r900.toml lacks " + a);
    toml.replace(at, a.size(), b);
  };
  replace("urdf = \"kr6r900.urdf\"", "urdf = \"" + (std::filesystem::path(NURBSD_KR6_TOML).parent_path() / "kr6r900.urdf").string() + "\"");
  if (!from.empty()) replace(from, to);
  return write_file(temp_dir("cycle-limits") / (name + ".toml"), toml);
}

TEST(NurbsPlanCycleLimits, Kr6TurnRateStepAtATangentKrlJoin) {
  // Four LINs around a 200 mm square at 250 mm/s; the second turns the tool 60 deg about Z, the third
  // goes on along the same straight line with that orientation: a tangent join where the turn rate
  // steps from 0.3 deg/mm to 0.
  const Plan p = plan("turn-step.src",
                      "DEF turn_step()\n"
                      "  $BASE = {X 500, Y 0, Z 250, A 0, B 0, C 0}\n"
                      "  PTP {X -100, Y -100, Z 0, A 0, B 90, C 0}\n"
                      "  $VEL.CP = 0.25\n"
                      "  $ORI_TYPE = #VAR\n"
                      "  LIN {X 100, Y -100, Z 0, A 0, B 90, C 0}\n"
                      "  LIN {X 100, Y 0, Z 0, A 60, B 90, C 0}\n"
                      "  LIN {X 100, Y 100, Z 0, A 60, B 90, C 0}\n"
                      "  LIN {X -100, Y 100, Z 0, A 60, B 90, C 0}\n"
                      "END\n",
                      kr6_with("kr6", "", ""), "");
  ASSERT_EQ(p.run.status, 0) << p.run.out;
  expect_within_limits(p, p.cycle, "KR6 KRL #VAR turn step");
}

TEST(NurbsPlanCycleLimits, Kr6XTangentPoseLineIntoTangentArc) {
  // Tool X along the tangent: on the line it does not turn, on the arc at v k. Starts along -X, where
  // the fixed tool orientation's X points.
  const Plan p = plan("tangent-arc.ngc",
                      "G21 G90 G17 G64 G54\nG1 F15000 X-50 Y0 Z0\nG3 X-100 Y-50 I0 J-50\nM2\n",
                      kr6_with("kr6-tangent", "solver = \"opw\"", "solver = \"opw\"\norientation_mode = \"x_tangent_pose\""), "");
  ASSERT_EQ(p.run.status, 0) << p.run.out;
  expect_within_limits(p, p.cycle, "KR6 x_tangent_pose G1 into G3");
}

TEST(NurbsPlanCycleLimits, GantryAtThePapersCycleStopsAtAG0IntoTheCircle) {
  // The paper's sample at 33.3 Hz with a 0.05 mm tolerance: the G0 along +X meets the circle, which
  // starts along +Y, at (200, 0, 0) in G54.
  std::ifstream in(std::string(NURBSD_SAMPLES_DIR) + "/paper-circle.ngc");
  std::stringstream text;
  text << in.rdbuf();
  const Plan p = plan("paper-circle.ngc", text.str(), NURBSD_GANTRY_TOML, "--cycle-hz 33.3 --tolerance 0.05");
  ASSERT_EQ(p.run.status, 0) << p.run.out;
  // Before the circle comes back to its start, 32 s later.
  const CornerPass pass = corner_pass(p.csv, {200, 0, 0}, 10.0);
  std::printf("[ gantry 33.3 Hz ] the corner is %.6f mm from the setpoints' polyline, %.6f mm from the nearest\n",
              pass.cut, pass.nearest);
  EXPECT_LE(pass.cut, 0.05 + 1e-9);
  // The junction speed a 33.3 Hz cycle allows at a right angle is below one cycle of path acceleration
  // (2 d / (T sin 45 deg) = 4.7 mm/s < A T = 45 mm/s): a stop, and a true one, with a setpoint there.
  EXPECT_LE(pass.nearest, 1e-9) << "the corner is passed, not stopped at";
  expect_within_limits(p, 1.0 / 33.3, "gantry 33.3 Hz G0 into G06.2");
}

TEST(NurbsPlanCycleLimits, GantryG61SquareStopsAtEveryCorner) {
  const Plan p = plan("g61-square.ngc",
                      "G21 G90 G17 G61 G54\nG1 F6000 X100 Y0\nX100 Y100\nX0 Y100\nX0 Y0\nM2\n", NURBSD_GANTRY_TOML,
                      "--max-accel 1000 --max-jerk 79000");
  ASSERT_EQ(p.run.status, 0) << p.run.out;
  // Exact stop: a setpoint at each corner (and so no velocity step across it).
  for (const Eigen::Vector3d& corner : {Eigen::Vector3d(100, 0, 0), Eigen::Vector3d(100, 100, 0), Eigen::Vector3d(0, 100, 0)})
    EXPECT_LE(corner_pass(p.csv, corner, 1e9).nearest, 1e-9) << "no setpoint at the corner " << corner.transpose();
  expect_within_limits(p, p.cycle, "gantry G61 square");
}


// A quadratic NURBS whose knot 0.5 is double: the curve is only C0 there, two straight legs (the control
// points on each side line up) that meet at a right angle at (50, 0), inside one block. As Fanuc G06.2, as
// LinuxCNC G6.2 (the same curve: K knot, R weight, P order), and as LinuxCNC G5.2, whose knots are uniform
// and which makes the same corner with a repeated control point (C'(u) = 0 at the knot from both sides).
// Before the corner was split off, each passed it at the full 100 mm/s: at 33.3 Hz the chord cut it by
// 0.71 mm (tolerance 0.005), at 1 kHz X's jerk was 667 times its limit; the G5.2 one never ended (its
// curvature near the repeated point, 300 mm from the origin in machine coordinates, was rounding: 9e13 /mm).
TEST(NurbsPlanCycleLimits, GantryStopsAtACornerInsideANurbs) {
  const std::string head = "G21 G90 G17 G54 G64\nG1 F6000 X0 Y0 Z0\n";
  const std::pair<const char*, std::string> programs[] = {
      {"fanuc-double-knot.ngc",
       "G06.2 P3 K0 X0 Y0 Z0 R1\nK0 X25 Y0 Z0 R1\nK0 X50 Y0 Z0 R1\nK0.5 X50 Y25 Z0 R1\nK0.5 X50 Y50 Z0 R1\nK1\nK1\nK1\n"},
      {"linuxcnc-double-knot.ngc",
       "G6.2 P3 K0 X0 Y0 R1\nX25 Y0 R1 K0\nX50 Y0 R1 K0\nX50 Y25 R1 K0.5\nX50 Y50 R1 K0.5\nG6.2 K1\nG6.2 K1\nG6.2 K1\n"},
      {"g5-repeated-point.ngc", "G5.2 P1 L3\nX25 Y0 P1\nX50 Y0 P1\nX50 Y0 P1\nX50 Y25 P1\nX50 Y50 P1\nG5.3\n"},
  };
  for (const auto& [name, curve] : programs) {
    for (const double hz : {33.3, 1000.0}) {
      const std::string what = std::string(name) + " at " + std::to_string(hz) + " Hz";
      const Plan p = plan(name, head + curve + "M2\n", NURBSD_GANTRY_TOML, "--cycle-hz " + std::to_string(hz));
      ASSERT_EQ(p.run.status, 0) << what << ": " << p.run.out;
      // A right angle is a stop at either rate (its junction speed is below one cycle of path acceleration):
      // a setpoint at rest on the corner, and so no chord across it.
      const CornerPass pass = corner_pass(p.csv, {50, 0, 0}, 1e9);
      std::printf("[ %s ] the corner is %.6f mm from the setpoints' polyline, %.6f mm from the nearest\n", what.c_str(),
                  pass.cut, pass.nearest);
      EXPECT_LE(pass.nearest, 1e-9) << what << ": the corner is passed, not stopped at";
      EXPECT_LE(pass.cut, p.machine.limits.tolerance_mm) << what;
      expect_within_limits(p, 1.0 / hz, what.c_str());
      // Both legs and the end are reached: the plan neither stalls nor cuts the path short.
      EXPECT_NEAR(p.csv.rows.back()[p.csv.column.at("y")], 50.0, 1e-6) << what;
    }
  }
}

// The property's own case, cut down: a G06.2 with the double knot 0.8499 at 138.9 Hz (chord error 58x).
TEST(NurbsPlanCycleLimits, SoakCaseDoubleKnotKeepsTheChordAndEveryMotor) {
  const double hz = 138.929;
  const Plan p = plan("soak-5550723.ngc",
                      "G21 G90 G17 G54 G64\nG1 F6588\nG1 X156.2749 Y125.1031 Z9.3179\n"
                      "G06.2 P3 K0.0000 X156.2749 Y125.1031 Z9.3179 R1.000\nK0.0000 X181.9189 Y135.4666 Z9.0185 R1.735\n"
                      "K0.0000 X143.7568 Y116.2322 Z11.5699 R1.544\nK0.8499 X178.2032 Y143.4610 Z11.8259 R1.961\n"
                      "K0.8499 X143.8336 Y121.4752 Z9.9234 R1.000\nK1.0000\nK1.0000\nK1.0000\nM2\n",
                      NURBSD_GANTRY_TOML, "--cycle-hz 138.929 --fit-tolerance 0.008250334165464255");
  ASSERT_EQ(p.run.status, 0) << p.run.out;
  // The curve passes through its middle control point at the double knot, where it turns by 168 deg.
  const CornerPass pass = corner_pass(p.csv, {143.7568, 116.2322, 11.5699}, 1e9);
  std::printf("[ soak 5550723 ] the corner is %.6f mm from the setpoints' polyline\n", pass.cut);
  EXPECT_LE(pass.cut, p.machine.limits.tolerance_mm);
  expect_within_limits(p, 1.0 / hz, "soak 5550723");
}

// Turns on the spot (issue #14): a move that only turns the tool, planned rest to rest as a rotation
// about one axis at a fixed point.

// Rest-to-rest time over distance d of the planner's jerk-limited profile (SCurveProfile: symmetric,
// constant jerk j up to acceleration a, cruise at v), closed form.
double s_curve_duration(double d, double v, double a, double j) {
  const auto accel_time = [&](double vp) { return vp * j >= a * a ? vp / a + a / j : 2.0 * std::sqrt(vp / j); };
  if (d >= v * accel_time(v)) return accel_time(v) + d / v;
  // No cruise: the peak speed vp whose accelerating and braking cover d (vp * accel_time(vp) = d).
  double vp = 0.5 * a * (-a / j + std::sqrt(a * a / (j * j) + 4.0 * d / a));
  if (vp * j < a * a) vp = std::cbrt(d * d * j / 4.0);
  return 2.0 * accel_time(vp);
}

// The rows of one program line, and their rotation angle from the first row's orientation.
struct TurnRows {
  std::vector<std::size_t> rows;
  double t0 = 0, t1 = 0;
};

TurnRows rows_of_line(const Csv& csv, int line) {
  TurnRows r;
  const std::size_t c = csv.column.at("line");
  for (std::size_t i = 0; i < csv.rows.size(); ++i)
    if (static_cast<int>(csv.rows[i][c]) == line) r.rows.push_back(i);
  if (!r.rows.empty()) {
    // The turn starts where the row before it stands (its last rest) and ends on its last row.
    const std::size_t first = r.rows.front();
    r.t0 = first > 0 ? csv.rows[first - 1][csv.column.at("t")] : 0.0;
    r.t1 = csv.rows[r.rows.back()][csv.column.at("t")];
  }
  return r;
}

Eigen::Quaterniond orientation_at(const Csv& csv, std::size_t row) {
  const auto& r = csv.rows[row];
  return Eigen::Quaterniond(r[csv.column.at("qw")], r[csv.column.at("qx")], r[csv.column.at("qy")], r[csv.column.at("qz")]);
}

// The tool's angular speed and acceleration by differences of the setpoints' orientations, rad/s and rad/s^2.
std::pair<double, double> orientation_peaks(const Csv& csv, double h) {
  double w_peak = 0, a_peak = 0, w_last = 0;
  for (std::size_t i = 1; i < csv.rows.size(); ++i) {
    const double w = orientation_at(csv, i).angularDistance(orientation_at(csv, i - 1)) / h;
    w_peak = std::max(w_peak, w);
    if (i >= 2) a_peak = std::max(a_peak, std::abs(w - w_last) / h);
    w_last = w;
  }
  return {w_peak, a_peak};
}

TEST(NurbsPlanTurnOnSpot, KrlLinThatOnlyTurnsIsARotationOfClosedFormDuration) {
  // 90 deg about the tool's working axis, then 45 deg back, at the KR6's G54 point: each a rotation at rest
  // at both ends, alpha = [path] max_orientation_accel_deg_s2, omega = V alpha / A (the path speed's
  // share), jerk J alpha / A. Then the same with the program's $VEL.ORI1 / $ACC.ORI1 below the machine's.
  for (const bool own_limits : {false, true}) {
    const std::string settings = own_limits ? "  $VEL.ORI1 = 120\n  $ACC.ORI1 = 400\n" : "";
    const Plan p = plan("turn.src",
                        "DEF turn()\n  $VEL.CP = 0.25\n" + settings +
                            "  LIN {X 500, Y 0, Z 250, A 0, B 90, C 0}\n"
                            "  LIN {X 500, Y 0, Z 250, A 90, B 90, C 0}\n"
                            "  LIN_REL {A -45}\n"
                            "END\n",
                        kr6_with("kr6-turn", "", ""), "");
    ASSERT_EQ(p.run.status, 0) << p.run.out;
    const planner::MotionLimits& l = p.machine.limits;
    const double ratio_alpha = own_limits ? 400.0 * M_PI / 180.0 : l.max_orientation_accel_rad_s2;
    const double a = ratio_alpha, j = l.max_jerk_mm_s3 * ratio_alpha / l.max_accel_mm_s2;
    const double w = std::min(l.max_feed_mm_s * ratio_alpha / l.max_accel_mm_s2, own_limits ? 120.0 * M_PI / 180.0 : 1e300);
    const int first_line = own_limits ? 5 : 3;  // the LIN to where the robot stands: no motion
    const double angles[2] = {M_PI / 2, M_PI / 4};
    for (int k = 0; k < 2; ++k) {
      const TurnRows turn = rows_of_line(p.csv, first_line + 1 + k);
      ASSERT_FALSE(turn.rows.empty()) << "line " << first_line + 1 + k;
      const double expected = s_curve_duration(angles[k], w, a, j);
      std::printf("[ KR6 turn %s ] %.0f deg in %.4f s, closed form %.4f s\n", own_limits ? "$ACC.ORI1" : "machine",
                  angles[k] * 180 / M_PI, turn.t1 - turn.t0, expected);
      // The plan leaves a stop at the first cycle at or after it arrives: up to a cycle at each end.
      EXPECT_NEAR(turn.t1 - turn.t0, expected, 2.0 * p.cycle + 1e-9);
      const Eigen::Quaterniond end = orientation_at(p.csv, turn.rows.back());
      // The first turn starts the program: its first row is a cycle into it (a turn of j T^3 / 6 there).
      const std::size_t before = turn.rows.front() > 0 ? turn.rows.front() - 1 : 0;
      EXPECT_NEAR(orientation_at(p.csv, before).angularDistance(end), angles[k], 1e-6 + j * std::pow(p.cycle, 3));
      for (std::size_t r : turn.rows)
        for (const char* c : {"mx", "my", "mz"})
          ASSERT_NEAR(p.csv.rows[r][p.csv.column.at(c)], p.csv.rows[turn.rows.front()][p.csv.column.at(c)], 1e-9)
              << "the tool point moves during a turn on the spot";
    }
    const auto [w_peak, a_peak] = orientation_peaks(p.csv, p.cycle);
    std::printf("[ KR6 turn ] orientation %.1f deg/s (limit %.1f), %.1f deg/s^2 (limit %.1f)\n", w_peak * 180 / M_PI,
                w * 180 / M_PI, a_peak * 180 / M_PI, a * 180 / M_PI);
    // The CSV's quaternions carry 9 decimals: up to ~4e-9 rad of angle per difference.
    EXPECT_LE(w_peak, w * (1 + 1e-6) + 4e-9 / p.cycle);
    // A difference of differences sees the jerk-limited ramp a cycle late at most: within J T of alpha.
    EXPECT_LE(a_peak, a + j * p.cycle + 8e-9 / (p.cycle * p.cycle));
    expect_within_limits(p, p.cycle, "KR6 KRL turn on the spot");
  }
}

TEST(NurbsPlanTurnOnSpot, XTangentPoseProgramThatStartsOffToolXTurnsFirst) {
  // The fixed tool orientation's X points along -X; the first move goes along +Y: tool X turns 90 deg
  // onto it at the start point, at rest, then the line and the tangent arc run as before.
  const Plan p = plan("tangent-start.ngc", "G21 G90 G17 G64 G54\nG1 F15000 X0 Y50 Z0\nG3 X-50 Y100 I-50 J0\nM2\n",
                      kr6_with("kr6-tangent-start", "solver = \"opw\"", "solver = \"opw\"\norientation_mode = \"x_tangent_pose\""),
                      "");
  ASSERT_EQ(p.run.status, 0) << p.run.out;
  const TurnRows line = rows_of_line(p.csv, 2);
  ASSERT_FALSE(line.rows.empty());
  // Rows of the turn first: the point stays at the start while the orientation turns by 90 deg.
  const auto mx = p.csv.col("mx"), my = p.csv.col("my");
  std::size_t turned = 0;
  while (turned < mx.size() && std::abs(my[turned] - my[0]) < 1e-9 && std::abs(mx[turned] - mx[0]) < 1e-9) ++turned;
  ASSERT_GT(turned, 10u);
  EXPECT_NEAR(orientation_at(p.csv, 0).angularDistance(orientation_at(p.csv, turned - 1)), M_PI / 2, 1e-3);
  expect_within_limits(p, p.cycle, "KR6 x_tangent_pose start turn");
  // nurbs-plan --check says the same program is fine.
  const auto dir = temp_dir("cycle-limits");
  const RunResult check = run_nurbs_plan((dir / "tangent-start.ngc").string() + " --machine " +
                                         (dir / "kr6-tangent-start.toml").string() + " --check");
  EXPECT_EQ(check.status, 0) << check.out;
}

}  // namespace
}  // namespace nurbsd::test
