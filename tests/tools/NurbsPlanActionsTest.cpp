// Operator actions replayed by nurbs-plan (--hold-at, --resume-at, --override-at, --abort-at) on a
// program of G1, G2 and G06.2, measured from the CSV: the machine never leaves the programmed
// geometry, speed, acceleration and jerk along the path and per axis stay within the limits
// through the stop and the restart, a hold rests until the resume, an override changes the speed
// while moving, and an abort stops as fast as the closed-form S-curve stop from that speed allows.

#include <gtest/gtest.h>

#include <cmath>

#include "ExactPathBuilder.hpp"
#include "MachineFile.hpp"
#include "MeasuredRun.hpp"
#include "RunNurbsPlan.hpp"

namespace nurbsd::test {
namespace {

using Eigen::Vector3d;

const machine::MachineFile machine = machine::load_machine_file(NURBSD_GANTRY_TOML);
const planner::MotionLimits& lim = machine.limits;
constexpr int nurbs_line = 4;   // the G06.2 block

const std::string program =
    "G21 G90 G17 G64 G54\nG1 X50 F6000\nG2 X100 Y-50 I0 J-50\n"
    "G06.2 P4 K0 X100 Y-50 Z0\nK0 X100 Y-80\nK0 X80 Y-110\nK0 X50 Y-110\nK1\nK1\nK1\nK1\n"
    "G1 X0\nM2\n";
const Vector3d program_end(0, -110, 0);

ExactPath exact_path() {
  ExactPathBuilder b(lim);
  b.line({0, 0, 0}, {50, 0, 0}, 100);
  b.arc({50, -50, 0}, 50, M_PI / 2, 0, 100);
  b.bezier({Vector3d(100, -50, 0), Vector3d(100, -80, 0), Vector3d(80, -110, 0), Vector3d(50, -110, 0)}, 100);
  b.line({50, -110, 0}, program_end, 100);
  return b.path();
}

struct PlannedRun : MeasuredRun {
  std::string out;  // what nurbs-plan printed
  double speed_at(double t) const {  // along the path, from the cycle that ends at t
    for (std::size_t i = 0; i < trace.t.size(); ++i)
      if (trace.t[i] >= t - 1e-12) return (proj.s[i + 1] - proj.s[i]) / lim.cycle_s;
    return 0;
  }
  std::size_t row_at(double t) const {
    std::size_t i = 0;
    while (i + 1 < trace.t.size() && trace.t[i] < t - 1e-12) ++i;
    return i;
  }
};

PlannedRun plan(const std::string& name, const std::string& actions) {
  static const ExactPath exact = exact_path();
  const auto dir = temp_dir("actions");
  const std::string ngc = write_file(dir / (name + ".ngc"), program);
  const std::string csv = (dir / (name + ".csv")).string();
  const RunResult r = run_nurbs_plan(ngc + " --machine " NURBSD_GANTRY_TOML " --csv " + csv + " " + actions);
  EXPECT_EQ(r.status, 0) << r.out;
  PlannedRun run;
  static_cast<MeasuredRun&>(run) = measure_run(csv, machine.interpreter.start_mm, exact, lim, machine.interpreter.blend_tolerance_mm);
  run.out = r.out;
  std::printf("[ %s %s ] %zu setpoints, %.4f s; peak speed %.4f mm/s, accel %.2f, jerk %.0f along the path; per axis "
              "accel %.1f %.1f, jerk %.0f %.0f; off path %.2e mm, chord error %.2e mm\n",
              name.c_str(), actions.c_str(), run.trace.t.size(), run.trace.t.back(), run.peaks.speed, run.peaks.accel,
              run.peaks.jerk, run.peaks.axis_accel.x(), run.peaks.axis_accel.y(), run.axis_jerk.x(), run.axis_jerk.y(),
              run.proj.off_path, run.proj.chord_error);
  return run;
}

std::string fmt_args(const char* option, double t) { return std::string(" ") + option + " " + std::to_string(t); }

// The jerk-limited stop from speed v at zero acceleration, A and J the path's: its distance and time.
struct Stop {
  double distance, time;
};
Stop closed_form_stop(double v) {
  const double A = lim.max_accel_mm_s2, J = lim.max_jerk_mm_s3;
  if (v >= A * A / J) return {0.5 * v * (v / A + A / J), v / A + A / J};
  const double t = std::sqrt(v / J);
  return {v * t, 2 * t};
}

// The unhindered run, and the middle of the time it spends on the G06.2 curve.
const PlannedRun& plain() {
  static const PlannedRun r = plan("plain", "");
  return r;
}
double middle_of(int line) {
  double t0 = 1e300, t1 = 0;
  for (std::size_t i = 0; i < plain().trace.t.size(); ++i)
    if (plain().trace.line[i] == line) t0 = std::min(t0, plain().trace.t[i]), t1 = std::max(t1, plain().trace.t[i]);
  return std::round(0.5 * (t0 + t1) * 1000) / 1000;
}

TEST(NurbsPlanActions, HoldOnTheCurveRestsUntilResumeThenRunsToTheEnd) {
  const double hold = middle_of(nurbs_line), resume = hold + 1.0;
  const PlannedRun r = plan("hold", fmt_args("--hold-at", hold) + fmt_args("--resume-at", resume));
  expect_within_limits(r, lim, 100);
  // Where the speed first reaches 0 after the hold, and where it leaves 0 again.
  std::size_t i = r.row_at(hold);
  const double v_hold = r.speed_at(hold);
  const Stop stop = closed_form_stop(v_hold);
  while (i + 1 < r.trace.t.size() && (r.trace.p[i + 1] - r.trace.p[i]).norm() > 1e-9) ++i;
  const std::size_t rest = i;
  while (i + 1 < r.trace.t.size() && (r.trace.p[i + 1] - r.trace.p[i]).norm() <= 1e-9) ++i;
  const double rest_from = r.trace.t[rest], rest_to = r.trace.t[i];
  std::printf("  hold at %.3f s from %.3f mm/s: at rest at %.3f s (closed-form stop %.4f s), moves again after %.3f s\n",
              hold, v_hold, rest_from, stop.time, rest_to);
  EXPECT_GT(v_hold, 10);  // held while moving
  EXPECT_EQ(r.trace.line[rest], nurbs_line);  // stopped on the curve
  EXPECT_LE(rest_from - hold, stop.time + 3 * lim.cycle_s);
  EXPECT_GE(rest_to, resume - 1e-9);  // rests until the resume
  EXPECT_LE(rest_to, resume + 2 * lim.cycle_s);
  EXPECT_LT((r.trace.p.back() - program_end).norm(), 1e-9);  // and runs to the end
  const double lower = lower_bound_time(exact_path(), lim.max_accel_mm_s2);
  std::printf("  time %.4f s / (lower bound %.4f s + hold %.3f s) = %.4f; unheld %.4f s / %.4f s = %.4f\n",
              r.trace.t.back(), lower, resume - hold, r.trace.t.back() / (lower + resume - hold), plain().trace.t.back(),
              lower, plain().trace.t.back() / lower);
  EXPECT_LT(r.trace.t.back() / (lower + resume - hold), 1.15);
}

TEST(NurbsPlanActions, HoldWithoutResumeEndsTheSetpointsAtRest) {
  const double hold = middle_of(nurbs_line);
  const PlannedRun r = plan("hold-only", fmt_args("--hold-at", hold));
  expect_within_limits(r, lim, 100);
  EXPECT_NE(r.out.find("stands held"), std::string::npos) << r.out;
  // The stop is written to its end, at rest on the curve, and nothing after it.
  EXPECT_NEAR(r.trace.t.back() - hold, closed_form_stop(r.speed_at(hold)).time, 2 * lim.cycle_s);
  EXPECT_EQ(r.trace.feed.back(), 0.0);
  EXPECT_GT(r.trace.feed[r.trace.feed.size() - 2], 0.0);
  EXPECT_EQ(r.trace.line.back(), nurbs_line);
}

TEST(NurbsPlanActions, OverrideHalfThenOneAndAHalfWhileMoving) {
  const double slow = 0.2, fast = middle_of(nurbs_line);
  const PlannedRun r = plan("override", "--override-at " + std::to_string(slow) + ":0.5 --override-at " + std::to_string(fast) + ":1.5");
  expect_within_limits(r, lim, 150);
  // Settled at half feed well before the second change, above the feed after it.
  double slow_peak = 0, fast_peak = 0;
  for (std::size_t i = 0; i < r.trace.t.size(); ++i) {
    const double v = (r.proj.s[i + 1] - r.proj.s[i]) / lim.cycle_s, t = r.trace.t[i];
    if (t > slow + 0.2 && t <= fast) slow_peak = std::max(slow_peak, v);
    if (t > fast) fast_peak = std::max(fast_peak, v);
  }
  std::printf("  peak speed at override 0.5: %.6f mm/s, at 1.5: %.4f mm/s\n", slow_peak, fast_peak);
  EXPECT_LE(slow_peak, 50 * (1 + 1e-6));
  EXPECT_GT(slow_peak, 49);
  EXPECT_GT(fast_peak, 100 * 1.2);
  EXPECT_LT((r.trace.p.back() - program_end).norm(), 1e-9);
}

TEST(NurbsPlanActions, AbortStopsOnThePathAsFastAsTheLimitsAllow) {
  const double abort = middle_of(nurbs_line + 8);  // the last line, G1 X0
  const double v0 = plain().speed_at(abort);
  const PlannedRun r = plan("abort", fmt_args("--abort-at", abort));
  expect_within_limits(r, lim, 100);
  const std::size_t at = r.row_at(abort);
  const double distance = r.proj.s.back() - r.proj.s[at + 1], time = r.trace.t.back() - r.trace.t[at];
  const Stop stop = closed_form_stop(v0);
  std::printf("  abort at %.3f s from %.4f mm/s: stopped in %.4f mm, %.4f s (closed form %.4f mm, %.4f s)\n", abort,
              v0, distance, time, stop.distance, stop.time);
  EXPECT_GT(v0, 90);
  EXPECT_GE(distance, stop.distance * (1 - 1e-3));  // nothing stops faster within the limits
  EXPECT_LE(distance, stop.distance * (1 + 1e-3));  // and this does, from the cycle of the abort
  EXPECT_NEAR(r.trace.p.back().y(), -110, 1e-9);  // on the line, short of its end
  EXPECT_GT(r.trace.p.back().x(), 1.0);
}

TEST(NurbsPlanActions, BadActionsAreRefusedNamingTheOption) {
  const auto dir = temp_dir("actions");
  const std::string ngc = write_file(dir / "bad.ngc", program);
  for (const char* bad : {"--override-at 1.0", "--override-at 1:2.5", "--hold-at -1", "--override-at x:0.5"}) {
    const RunResult r = run_nurbs_plan(ngc + " --machine " NURBSD_GANTRY_TOML " " + bad);
    EXPECT_NE(r.status, 0) << bad;
    EXPECT_NE(r.out.find(std::string(bad).substr(0, std::string(bad).find(' '))), std::string::npos) << r.out;
  }
}

}  // namespace
}  // namespace nurbsd::test
