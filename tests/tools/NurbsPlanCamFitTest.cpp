// Dense CAM output through nurbs-plan (issue #4): circles of R 5..50 mm in 0.01 mm chords whose
// points are rounded to 1e-4 mm, as a 4-decimal post prints them, and a square of such chords.
// From the CSV: the speed reaches what the exact circle allows (its formula written out here), every
// setpoint lies within the fit tolerance of the programmed polyline, the corners stay within it, and
// speed, acceleration and jerk (finite differences of the positions) keep the machine's limits.
// Also the machine key [path].fit_tolerance_mm.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

#include "MachineFile.hpp"
#include "RunNurbsPlan.hpp"
#include "SetpointTrace.hpp"

namespace nurbsd::test {
namespace {

using Eigen::Vector3d;

// The shipped gantry without its axes' jerk limits: this is about what fitting gives, and the
// circle's cap written out below has no per-axis jerk term (NurbsPlanLimitsTest has them).
const std::string machine_toml = [] {
  std::ifstream in(NURBSD_GANTRY_TOML);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  text = std::regex_replace(text, std::regex("\nmax_jerk = [0-9.]+"), "");
  return write_file(temp_dir("camfit-machine") / "gantry-xyz.toml", text);
}();
const machine::MachineFile machine = machine::load_machine_file(machine_toml);
const planner::MotionLimits& lim = machine.limits;
const double fit_tolerance = machine.fit.tolerance_mm;

Vector3d rounded(const Vector3d& p) {
  return {std::round(p.x() * 1e4) / 1e4, std::round(p.y() * 1e4) / 1e4, std::round(p.z() * 1e4) / 1e4};
}

std::string program_of(const std::vector<Vector3d>& points) {
  std::ostringstream p;
  p << "G21 G90 G17 G64 G54\nG1 F15000\n" << std::fixed;
  p.precision(4);
  for (std::size_t i = 1; i < points.size(); ++i) p << "X" << points[i].x() << " Y" << points[i].y() << "\n";
  p << "M2\n";
  return p.str();
}

// The programmed polyline sampled every 2 um (SetpointTrace measures against samples).
ExactPath sampled(const std::vector<Vector3d>& points, double cap) {
  ExactPath path;
  path.add(points.front(), cap);
  for (std::size_t i = 1; i < points.size(); ++i) {
    const int n = std::max(1, static_cast<int>(std::ceil((points[i] - points[i - 1]).norm() / 0.002)));
    for (int j = 1; j <= n; ++j) path.add(points[i - 1] + (points[i] - points[i - 1]) * (double(j) / n), cap);
  }
  return path;
}

struct PlannedRun {
  Trace trace;
  Peaks peaks;
  Projection proj;
  double duration = 0;
};

// A polygon's corners: at[k] ends side k, which programs lines 3 + k * lines_per_side on.
struct Corners {
  std::vector<Vector3d> at;
  int lines_per_side = 1;
  int side(int line) const { return (line - 3) / lines_per_side; }
};

// The arc length for the finite differences is the setpoints' own chords (a projection onto the
// rounded polyline's kinks jitters), through the corner where a chord cuts one.
PlannedRun plan(const std::string& name, const std::vector<Vector3d>& points, const std::string& extra = "",
                const Corners& corners = {}) {
  const auto dir = temp_dir("camfit");
  const std::string ngc = write_file(dir / (name + ".ngc"), program_of(points));
  const std::string csv = (dir / (name + ".csv")).string();
  const RunResult r = run_nurbs_plan(ngc + " --machine " + machine_toml + " --csv " + csv + extra);
  EXPECT_EQ(r.status, 0) << r.out;
  PlannedRun run;
  run.trace = read_trace(csv);
  run.duration = run.trace.t.back();
  const Vector3d start = machine.interpreter.start_mm;
  run.proj = project(run.trace, start, sampled(points, lim.max_feed_mm_s), lim.max_feed_mm_s * lim.cycle_s);
  std::vector<double> s{0.0};
  Vector3d last = start;
  int last_line = run.trace.line.front();
  for (std::size_t i = 0; i < run.trace.p.size(); ++i) {
    const Vector3d& p = run.trace.p[i];
    const int line = run.trace.line[i];
    double step = (p - last).norm();
    if (!corners.at.empty() && corners.side(line) > corners.side(last_line)) {
      const Vector3d& c = corners.at[static_cast<std::size_t>(corners.side(last_line))];
      step = (c - last).norm() + (p - c).norm();
    }
    s.push_back(s.back() + step), last = p, last_line = line;
  }
  run.peaks = measure(run.trace, start, s, lim.cycle_s);
  return run;
}

void expect_within_limits(const PlannedRun& r) {
  // Setpoints are on the fitted curve, within the fit tolerance of the polyline (CSV: 1e-9 mm);
  // their chords add at most the chord tolerance.
  EXPECT_LE(r.proj.off_path, fit_tolerance + 1e-8);
  EXPECT_LE(r.proj.chord_error, fit_tolerance + lim.tolerance_mm + 1e-8);
  EXPECT_LE(r.peaks.speed, lim.max_feed_mm_s * (1 + 1e-6));
  EXPECT_LE(r.peaks.accel, lim.max_accel_mm_s2 * (1 + 1e-3));
  EXPECT_LE(r.peaks.jerk, lim.max_jerk_mm_s3 * (1 + 1e-3));
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_LE(r.peaks.axis_speed[static_cast<int>(i)], lim.axes[i].max_velocity * (1 + 1e-6)) << "axis " << i;
    EXPECT_LE(r.peaks.axis_accel[static_cast<int>(i)], lim.axes[i].max_accel * (1 + 1e-3)) << "axis " << i;
  }
}

// What a circle of radius r allows on this machine (the issue's limits): feed, chord error, the
// normal acceleration X and Y leave next to full tangential, and jerk.
double circle_cap(double r) {
  const double d = lim.tolerance_mm, T = lim.cycle_s, a = lim.max_accel_mm_s2;
  const double ax = std::min(lim.axes[0].max_accel, lim.axes[1].max_accel);
  return std::min({lim.max_feed_mm_s, 2 * std::sqrt(d * (2 * r - d)) / T, std::sqrt(std::min(a, std::sqrt(ax * ax - a * a)) * r),
                   std::cbrt(lim.max_jerk_mm_s3 * r * r)});
}

class RoundedCircle : public testing::TestWithParam<double> {};

TEST_P(RoundedCircle, ReachesTheExactCirclesSpeedWithinToleranceOfThePoints) {
  const double r = GetParam();
  const int n = static_cast<int>(std::ceil(2 * M_PI * r / 0.01));
  std::vector<Vector3d> points;
  for (int i = 0; i <= n; ++i) {
    const double phi = 2 * M_PI * i / n;
    points.push_back(rounded({r * std::sin(phi), r - r * std::cos(phi), 0}));
  }
  const std::string name = "circle-r" + std::to_string(static_cast<int>(r));
  const PlannedRun fitted = plan(name, points);
  const PlannedRun lines = plan(name + "-lines", points, " --fit-tolerance 0");
  // The exact circle at its cap, from rest to rest: the time-optimal bound with acceleration only.
  ExactPath exact;
  for (int i = 0; i <= 20000; ++i) {
    const double phi = 2 * M_PI * i / 20000;
    exact.add({r * std::sin(phi), r - r * std::cos(phi), 0}, circle_cap(r));
  }
  const double bound = lower_bound_time(exact, lim.max_accel_mm_s2);
  std::printf("[ %s ] cap %.2f mm/s: fitted peak %.2f mm/s in %.3f s (%.3f of the bound), lines %.2f mm/s in %.3f s;\n"
              "  off the polyline %.2e mm, chord error %.2e mm, accel %.1f, jerk %.0f\n",
              name.c_str(), circle_cap(r), fitted.peaks.speed, fitted.duration, fitted.duration / bound, lines.peaks.speed,
              lines.duration, fitted.proj.off_path, fitted.proj.chord_error, fitted.peaks.accel, fitted.peaks.jerk);
  expect_within_limits(fitted);
  EXPECT_GE(fitted.peaks.speed, 0.97 * circle_cap(r));
  EXPECT_LT(fitted.duration / bound, 1.15);
  EXPECT_LT(fitted.duration, lines.duration);
  // The lines move on through each fitted curve: from the first (3: after two set-up lines) to the last.
  EXPECT_EQ(fitted.trace.line.front(), 3);
  EXPECT_TRUE(std::is_sorted(fitted.trace.line.begin(), fitted.trace.line.end()));
  EXPECT_EQ(fitted.trace.line.back(), n + 2);
}

INSTANTIATE_TEST_SUITE_P(Radii, RoundedCircle, testing::Values(5.0, 20.0, 50.0),
                         [](const testing::TestParamInfo<double>& info) { return "R" + std::to_string(int(info.param)); });

TEST(RoundedSquare, KeepsItsCornersWithinTheFitTolerance) {
  const Vector3d corner[] = {{0, 0, 0}, {20, 0, 0}, {20, 20, 0}, {0, 20, 0}, {0, 0, 0}};
  std::vector<Vector3d> points{corner[0]};
  for (int side = 0; side < 4; ++side)
    for (int i = 1; i <= 2000; ++i)  // a slight wave, rounded: no side is exactly straight
      points.push_back(rounded(corner[side] + (corner[side + 1] - corner[side]) * (i / 2000.0) +
                               Vector3d(0, 0, 0.0003 * std::sin(i * 0.05))));
  const PlannedRun r = plan("square", points, "", Corners{{corner[1], corner[2], corner[3]}, 2000});
  expect_within_limits(r);
  for (int c = 1; c < 4; ++c) {
    double nearest = 1e300;
    for (const Vector3d& p : r.trace.p) nearest = std::min(nearest, (p - corner[c]).norm());
    EXPECT_LE(nearest, fit_tolerance) << "corner " << c;
  }
  std::printf("[ square ] %.3f s, peak %.2f mm/s, off the polyline %.2e mm\n", r.duration, r.peaks.speed, r.proj.off_path);
}

TEST(MachineFitTolerance, IsReadDefaultsToTheChordToleranceAndRefusesNegative) {
  EXPECT_DOUBLE_EQ(machine.fit.tolerance_mm, 0.005);
  EXPECT_DOUBLE_EQ(machine::load_machine_file(NURBSD_KR6_TOML).fit.tolerance_mm, 0.01);  // no key: [path].tolerance_mm
  std::ifstream in(NURBSD_GANTRY_TOML);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  text.replace(text.find("fit_tolerance_mm = 0.005"), 24, "fit_tolerance_mm = -0.1");
  const std::string file = write_file(temp_dir("fitkey") / "negative.toml", text);
  try {
    machine::load_machine_file(file);
    ADD_FAILURE() << "a negative fit tolerance loaded";
  } catch (const machine::MachineFileError& e) {
    EXPECT_TRUE(std::regex_search(e.what(), std::regex(R"(negative\.toml:\d+:\d+: \[path\]\.fit_tolerance_mm: expected .* at least 0)")))
        << e.what();
  }
}

}  // namespace
}  // namespace nurbsd::test
