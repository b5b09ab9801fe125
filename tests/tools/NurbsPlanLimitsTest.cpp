// nurbs-plan's setpoints measured from its CSV by finite differences, against the machine's
// limits and the exact geometry, on the paper's circle (G06.2), a square with G64 P0.05 corners,
// a 0.01 mm polyline circle and a G1/G2/G3/G06.2 mix; each on the shipped gantry and on one whose
// axes' jerk binds. The lower bound on the time is computed here: forward and backward passes on
// a fine grid with the same speed and acceleration limits (ExactPathBuilder), jerk ignored; for the
// square along its corners rounded by the widest arc within P, which bounds any blend within P.
// Plain G64 rounds corners within the machine's blend tolerance: only there may setpoints leave the
// programmed geometry.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "ExactPathBuilder.hpp"
#include "MachineFile.hpp"
#include "MeasuredRun.hpp"
#include "RunNurbsPlan.hpp"

namespace nurbsd::test {
namespace {

using Eigen::Vector3d;

struct Machine {
  std::string toml;
  machine::MachineFile file;
  const planner::MotionLimits& lim() const { return file.limits; }
};

Machine load(const std::string& toml) { return {toml, machine::load_machine_file(toml)}; }

// The gantry with every axis's jerk 10 % above the path's 50000 mm/s^3: the turning terms then
// take the speed down on the mix's 20 mm arc and the 50 mm polyline circle at full feed.
const Machine& jerk_bound() {
  static const Machine m = [] {
    std::ifstream in(NURBSD_GANTRY_TOML);
    std::string text((std::istreambuf_iterator<char>(in)), {});
    for (const std::string from : {"max_jerk = 100000.0", "max_jerk = 80000.0"})
      for (std::size_t at; (at = text.find(from)) != std::string::npos;) text.replace(at, from.size(), "max_jerk = 55000.0");
    return load(write_file(temp_dir("limits") / "gantry-axis-jerk.toml", text));
  }();
  return m;
}

const Machine& gantry() {
  static const Machine m = load(NURBSD_GANTRY_TOML);
  return m;
}

struct Outcome : MeasuredRun {
  double duration = 0, lower_bound = 0;
};

Outcome plan_and_measure(const std::string& name, const Machine& m, const std::string& program, const ExactPath& exact,
                         const std::string& extra_args = "", double blend_mm = -1) {
  const auto dir = temp_dir("limits");
  const std::string ngc = write_file(dir / (name + ".ngc"), program);
  const std::string csv = (dir / (name + ".csv")).string();
  const RunResult r = run_nurbs_plan(ngc + " --machine " + m.toml + " --csv " + csv + extra_args);
  EXPECT_EQ(r.status, 0) << r.out;
  const planner::MotionLimits& lim = m.lim();
  Outcome o;
  static_cast<MeasuredRun&>(o) = measure_run(csv, m.file.interpreter.start_mm, exact, lim,
                                                 blend_mm >= 0 ? blend_mm : m.file.interpreter.blend_tolerance_mm);
  const Trace& tr = o.trace;
  EXPECT_EQ(tr.header.rfind("t,x,y,z,feed,line", 0), 0u) << tr.header;
  o.duration = tr.t.back();
  o.lower_bound = lower_bound_time(exact, lim.max_accel_mm_s2);
  std::printf("[ %s on %s ] %zu setpoints; peak speed %.6f mm/s, accel %.3f mm/s^2, jerk %.1f mm/s^3 along the path;\n"
              "  per axis X Y Z: speed %.3f %.3f %.3f, accel %.3f %.3f %.3f, jerk %.0f %.0f %.0f (over %d cycles; "
              "one cycle %.0f %.0f %.0f);\n"
              "  chord error %.3e mm, off path %.3e mm; time %.4f s / lower bound %.4f s = %.4f\n",
              name.c_str(), m.file.path.filename().c_str(), tr.t.size(), o.peaks.speed, o.peaks.accel, o.peaks.jerk,
              o.peaks.axis_speed.x(), o.peaks.axis_speed.y(), o.peaks.axis_speed.z(), o.peaks.axis_accel.x(),
              o.peaks.axis_accel.y(), o.peaks.axis_accel.z(), o.axis_jerk.x(), o.axis_jerk.y(), o.axis_jerk.z(),
              jerk_cycles, o.peaks.axis_jerk.x(), o.peaks.axis_jerk.y(), o.peaks.axis_jerk.z(), o.proj.chord_error,
              o.proj.off_path, o.duration, o.lower_bound, o.duration / o.lower_bound);
  return o;
}

void expect_within_limits(const Outcome& o, const planner::MotionLimits& lim, double feed) {
  expect_within_limits(static_cast<const MeasuredRun&>(o), lim, feed);
  EXPECT_LT(o.duration / o.lower_bound, 1.15);
}

struct TestProgram {
  std::string text;
  ExactPath exact;
  double feed = 0;
  std::string args;  // more nurbs-plan options
  double blend_mm = -1;  // its G64 P; < 0: the machine's blend tolerance
};

TestProgram paper_circle(const planner::MotionLimits& lim) {
  ExactPathBuilder b(lim);
  b.line({0, 0, 0}, {200, 0, 0}, 40);
  b.limit_last(b.corner_cap({1, 0, 0}, {0, 1, 0}, 200));
  b.arc({0, 0, 0}, 200, 0, 2 * M_PI, 40);
  return {"G21 G90 G17 G64 G54\nG1 X200 Y0 F2400\n"
          "G06.2 P3 K0 X200 Y0 Z0 R1\nK0 X200 Y200 R0.5\nK0 X-200 Y200 R0.5\nK0.25 X-200 Y0 R1\n"
          "K0.5 X-200 Y-200 R0.5\nK0.5 X200 Y-200 R0.5\nK0.75 X200 Y0 R1\nK1\nK1\nK1\nM2\n",
          b.path(), 40};
}

constexpr double square_P = 0.05;

// The square's exact path for the lower bound: each 90 deg corner rounded by the widest arc within P of
// it (tangent to both legs, its midpoint P from the corner: r = P sin 45 / (1 - sin 45)). No path within P
// of the corner turns with a larger radius, so its caps bound any blend's from above.
TestProgram square(const planner::MotionLimits& lim) {
  const double r = square_P * std::sin(M_PI / 4) / (1 - std::sin(M_PI / 4));
  ExactPathBuilder b(lim);
  b.line({0, 0, 0}, {100 - r, 0, 0}, 100);
  b.arc({100 - r, r, 0}, r, -M_PI / 2, 0, 100);
  b.line({100, r, 0}, {100, 100 - r, 0}, 100);
  b.arc({100 - r, 100 - r, 0}, r, 0, M_PI / 2, 100);
  b.line({100 - r, 100, 0}, {r, 100, 0}, 100);
  b.arc({r, 100 - r, 0}, r, M_PI / 2, M_PI, 100);
  b.line({0, 100 - r, 0}, {0, 0, 0}, 100);
  return {"G21 G90 G17 G64 P0.05 G54\nG1 X100 F6000\nY100\nX0\nY0\nM2\n", b.path(), 100, "", square_P};
}

// The blend deviation: every setpoint within P of the programmed square, every corner within P of the
// setpoints' polyline (its chords lie inside the blend by up to the chord tolerance), and P used: no
// corner is cut by less than 0.9 P.
void expect_square_blends_within_P(const Outcome& o, const Machine& m) {
  const std::vector<Vector3d> c{{0, 0, 0}, {100, 0, 0}, {100, 100, 0}, {0, 100, 0}, {0, 0, 0}};
  std::vector<Vector3d> p{m.file.interpreter.start_mm};
  p.insert(p.end(), o.trace.p.begin(), o.trace.p.end());
  const auto to_polyline = [](const Vector3d& x, const std::vector<Vector3d>& poly) {
    double d = 1e300;
    for (std::size_t i = 0; i + 1 < poly.size(); ++i) d = std::min(d, distance_to_segment(x, poly[i], poly[i + 1]));
    return d;
  };
  double off_square = 0.0;
  for (const Vector3d& x : p) off_square = std::max(off_square, to_polyline(x, c));
  EXPECT_LE(off_square, square_P * (1 + 1e-9));
  for (std::size_t i = 1; i < 4; ++i) {
    const double cut = to_polyline(c[i], p);
    EXPECT_LE(cut, square_P + m.lim().tolerance_mm) << "corner " << i;
    EXPECT_GE(cut, 0.9 * square_P) << "corner " << i;
  }
  std::printf("[ square P0.05 ] off the square %.6f mm, corners cut by %.6f %.6f %.6f mm\n", off_square,
              to_polyline(c[1], p), to_polyline(c[2], p), to_polyline(c[3], p));
}

TestProgram polyline_circle(const planner::MotionLimits& lim) {
  // 10 mm of a circle of radius 50 mm through the start point, in chords of 0.01 mm, at full feed. Two
  // or more kinks fall within one third difference above 3.3 mm/s at 1 kHz, and each keeps only its
  // share of the axes' jerk (KinkSpeedLimit): about 2 mm/s, so the whole circle would take minutes.
  const double r = 50;
  const int n = 1000;
  std::ostringstream program;
  program.precision(10);
  program << "G21 G90 G17 G64 G54\nG1 F15000\n";
  std::vector<Vector3d> v;
  for (int i = 0; i <= n; ++i) {
    const double phi = 0.01 * i / r;
    v.emplace_back(r * std::sin(phi), r - r * std::cos(phi), 0);
    if (i > 0) program << "X" << std::fixed << v.back().x() << " Y" << v.back().y() << "\n";
  }
  program << "M2\n";
  ExactPathBuilder b(lim);
  for (int i = 0; i < n; ++i) {
    b.line(v[i], v[i + 1], 250);
    if (i + 1 < n)
      b.limit_last(b.corner_cap((v[i + 1] - v[i]).normalized(), (v[i + 2] - v[i + 1]).normalized(), (v[i + 1] - v[i]).norm()));
  }
  // The lines as programmed, each kink a junction (fitted into curves: NurbsPlanCamFitTest).
  return {program.str(), b.path(), 250, " --fit-tolerance 0"};
}

TestProgram mix(const planner::MotionLimits& lim) {
  // Tangent joins throughout but for the last corner: line, G3, cubic G06.2, line, G3, line, corner, line.
  ExactPathBuilder b(lim);
  b.line({0, 0, 0}, {50, 0, 0}, 100);
  b.arc({50, 50, 0}, 50, -M_PI / 2, 0, 100);
  b.bezier({Vector3d(100, 50, 0), Vector3d(100, 80, 0), Vector3d(80, 110, 0), Vector3d(50, 110, 0)}, 100);
  b.line({50, 110, 0}, {0, 110, 0}, 100);
  b.arc({0, 90, 0}, 20, M_PI / 2, M_PI, 100);
  b.line({-20, 90, 0}, {-20, 0, 0}, 100);
  b.limit_last(b.corner_cap({0, -1, 0}, {1, 0, 0}, 20));
  b.line({-20, 0, 0}, {0, 0, 0}, 100);
  return {"G21 G90 G17 G64 G54\nG1 X50 F6000\nG3 X100 Y50 I0 J50\n"
          "G06.2 P4 K0 X100 Y50 Z0\nK0 X100 Y80\nK0 X80 Y110\nK0 X50 Y110\nK1\nK1\nK1\nK1\n"
          "G1 X0\nG3 X-20 Y90 I0 J-20\nG1 Y0\nX0\nM2\n",
          b.path(), 100};
}

Outcome check(const std::string& name, const Machine& m, TestProgram (*make)(const planner::MotionLimits&)) {
  const TestProgram p = make(m.lim());
  const Outcome o = plan_and_measure(name, m, p.text, p.exact, p.args, p.blend_mm);
  expect_within_limits(o, m.lim(), p.feed);
  return o;
}

TEST(NurbsPlanLimits, PaperCircleAsG06_2) { check("paper-circle", gantry(), paper_circle); }

TEST(NurbsPlanLimits, SquareWithG64Corners) {
  expect_square_blends_within_P(check("square", gantry(), square), gantry());
}

TEST(NurbsPlanLimits, DensePolylineCircle) { check("polyline-circle", gantry(), polyline_circle); }

TEST(NurbsPlanLimits, LinesArcsAndNurbsMixed) { check("mix", gantry(), mix); }

// The same programs where the axes' jerk binds: still within every axis's jerk, measured.
TEST(NurbsPlanAxisJerk, PaperCircleAsG06_2) { check("paper-circle", jerk_bound(), paper_circle); }

TEST(NurbsPlanAxisJerk, SquareWithG64Corners) {
  expect_square_blends_within_P(check("square", jerk_bound(), square), jerk_bound());
}

TEST(NurbsPlanAxisJerk, DensePolylineCircleIsSlowedByTheAxesJerk) {
  const Outcome o = check("polyline-circle", jerk_bound(), polyline_circle);
  const TestProgram p = polyline_circle(gantry().lim());
  const Outcome free = plan_and_measure("polyline-circle", gantry(), p.text, p.exact, p.args);
  EXPECT_GT(o.duration, free.duration * 1.01);  // the limit took the speed down
}

TEST(NurbsPlanAxisJerk, LinesArcsAndNurbsMixedIsSlowedByTheAxesJerk) {
  const Outcome o = check("mix", jerk_bound(), mix);
  const Outcome free = plan_and_measure("mix", gantry(), mix(gantry().lim()).text, mix(gantry().lim()).exact);
  EXPECT_GT(o.duration, free.duration * 1.005);
}

}  // namespace
}  // namespace nurbsd::test
