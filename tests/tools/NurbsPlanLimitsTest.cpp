// nurbs-plan's setpoints measured from its CSV by finite differences, against the machine's
// limits and the exact geometry, on the paper's circle (G06.2), a square with G64 P0.05 corners,
// a 0.01 mm polyline circle and a G1/G2/G3/G06.2 mix. The lower bound on the time is computed
// here: forward and backward passes on a fine grid with the same speed and acceleration limits,
// jerk ignored (for the square: along its corners rounded by the widest arc within P).

#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <sstream>

#include "MachineFile.hpp"
#include "RunNurbsPlan.hpp"
#include "SetpointTrace.hpp"

namespace nurbsd::test {
namespace {

using Eigen::Vector3d;

const tools::MachineFile machine = tools::load_machine_file(NURBSD_GANTRY_TOML);
const planner::MotionLimits& lim = machine.limits;
constexpr double ds = 0.002;  // mm, spacing of the exact path's samples

// The speed limits as the issue states them, written out here again from the formulas.
double line_cap(const Vector3d& dir, double feed) {
  double v = std::min(feed, lim.max_feed_mm_s);
  for (int i = 0; i < 3; ++i)
    if (std::abs(dir[i]) > 0) v = std::min(v, lim.axes[static_cast<std::size_t>(i)].max_velocity / std::abs(dir[i]));
  return v;
}

// A plane curve in XY of curvature k with unit tangent dir.
double curve_cap(double k, const Vector3d& dir, double feed) {
  double v = line_cap(dir, feed);
  if (k <= 0) return v;
  const double d = lim.tolerance_mm, T = lim.cycle_s, a = lim.max_accel_mm_s2;
  v = std::min(v, std::min(M_PI / k, 2 * std::sqrt(d * (2 / k - d))) / T);
  // Normal acceleration: what X and Y leave next to full tangential acceleration.
  const double ax = std::min(lim.axes[0].max_accel, lim.axes[1].max_accel);
  v = std::min(v, std::sqrt(std::min(a, std::sqrt(ax * ax - a * a)) / k));
  return std::min(v, std::cbrt(lim.max_jerk_mm_s3 / (k * k)));
}

// The corner rule of JunctionSpeedLimit (the planner's velocity limit at a kink).
double corner_cap(const Vector3d& t_in, const Vector3d& t_out, double shorter) {
  const Vector3d turn = t_out - t_in;
  if (turn.norm() < 1e-7) return 1e300;
  const double T = lim.cycle_s;
  double v = 2 * lim.tolerance_mm / (T * 0.5 * turn.norm());
  if (shorter >= lim.max_feed_mm_s * T) v = std::min(v, lim.max_jerk_mm_s3 * T * T / turn.norm());
  for (std::size_t i = 0; i < 3; ++i)
    if (std::abs(turn[i]) > 1e-15)
      v = std::min({v, lim.axes[i].max_accel * T / std::abs(turn[i]), std::sqrt(lim.axes[i].max_accel * shorter / std::abs(turn[i]))});
  return v < lim.max_accel_mm_s2 * T ? 0.0 : v;
}

void add_line(ExactPath& path, const Vector3d& a, const Vector3d& b, double feed) {
  const Vector3d dir = (b - a).normalized();
  const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / ds)));
  for (int i = path.points.empty() ? 0 : 1; i <= n; ++i) path.add(a + (b - a) * (double(i) / n), line_cap(dir, feed));
}

// Arc in XY about centre from angle phi0 to phi1 (signed sweep).
void add_arc(ExactPath& path, const Vector3d& centre, double r, double phi0, double phi1, double feed) {
  const int n = std::max(1, static_cast<int>(std::ceil(std::abs(phi1 - phi0) * r / ds)));
  const double sense = phi1 > phi0 ? 1.0 : -1.0;
  for (int i = path.points.empty() ? 0 : 1; i <= n; ++i) {
    const double phi = phi0 + (phi1 - phi0) * i / n;
    const Vector3d dir = sense * Vector3d(-std::sin(phi), std::cos(phi), 0);
    path.add(centre + r * Vector3d(std::cos(phi), std::sin(phi), 0), curve_cap(1 / r, dir, feed));
  }
}

// Cubic Bezier (a clamped non-rational cubic NURBS with one span), sampled by Bernstein form.
void add_bezier(ExactPath& path, const std::array<Vector3d, 4>& P, double feed) {
  auto at = [&](double u, int order) {
    const double v = 1 - u;
    if (order == 0) return Vector3d(v * v * v * P[0] + 3 * u * v * v * P[1] + 3 * u * u * v * P[2] + u * u * u * P[3]);
    if (order == 1) return Vector3d(3 * (v * v * (P[1] - P[0]) + 2 * u * v * (P[2] - P[1]) + u * u * (P[3] - P[2])));
    return Vector3d(6 * (v * (P[2] - 2 * P[1] + P[0]) + u * (P[3] - 2 * P[2] + P[1])));
  };
  const double polygon = (P[1] - P[0]).norm() + (P[2] - P[1]).norm() + (P[3] - P[2]).norm();
  const int n = static_cast<int>(std::ceil(polygon / ds));
  for (int i = 1; i <= n; ++i) {
    const double u = double(i) / n;
    const Vector3d d1 = at(u, 1), d2 = at(u, 2);
    const double k = d1.cross(d2).norm() / std::pow(d1.norm(), 3);
    path.add(at(u, 0), curve_cap(k, d1.normalized(), feed));
  }
}

struct Outcome {
  Peaks peaks;
  Projection proj;
  double duration = 0, lower_bound = 0;
  double meter_chord_error = 0;  // what nurbs-plan measured against the curves it followed
};

// Arc length along the setpoints themselves (the start first): G64 rounds the programmed corners,
// so the path they follow is not the exact one there; between setpoints the chord is the path to
// within (v T k)^2 / 24 of its length.
std::vector<double> chord_lengths(const Trace& tr, const Vector3d& start) {
  std::vector<double> s{0.0};
  Vector3d at = start;
  for (const Vector3d& p : tr.p) s.push_back(s.back() + (p - at).norm()), at = p;
  return s;
}

double meter_chord_error(const std::string& out) {
  std::smatch m;
  EXPECT_TRUE(std::regex_search(out, m, std::regex(R"("max_chord_error_mm": ([0-9.e+-]+))"))) << out;
  return m.empty() ? 1e300 : std::stod(m[1]);
}

Outcome plan_and_measure(const std::string& name, const std::string& program, const ExactPath& exact) {
  const auto dir = temp_dir("limits");
  const std::string ngc = write_file(dir / (name + ".ngc"), program);
  const std::string csv = (dir / (name + ".csv")).string();
  const RunResult r = run_nurbs_plan(ngc + " --machine " + NURBSD_GANTRY_TOML + " --csv " + csv + " --json");
  EXPECT_EQ(r.status, 0) << r.out;
  const Trace tr = read_trace(csv);
  EXPECT_EQ(tr.header.rfind("t,x,y,z,feed,line", 0), 0u) << tr.header;
  Outcome o;
  const Vector3d start = machine.interpreter.start_mm;
  o.proj = project(tr, start, exact, lim.max_feed_mm_s * lim.cycle_s);
  o.peaks = measure(tr, start, chord_lengths(tr, start), lim.cycle_s);
  o.meter_chord_error = meter_chord_error(r.out);
  o.duration = tr.t.back();
  o.lower_bound = lower_bound_time(exact, lim.max_accel_mm_s2);
  std::printf("[ %s ] %zu setpoints; peak speed %.6f mm/s, accel %.3f mm/s^2, jerk %.1f mm/s^3 along the path;\n"
              "  per axis X Y Z: speed %.3f %.3f %.3f, accel %.3f %.3f %.3f, jerk %.0f %.0f %.0f;\n"
              "  chord error %.3e mm, off path %.3e mm; time %.4f s / lower bound %.4f s = %.4f\n",
              name.c_str(), tr.t.size(), o.peaks.speed, o.peaks.accel, o.peaks.jerk, o.peaks.axis_speed.x(),
              o.peaks.axis_speed.y(), o.peaks.axis_speed.z(), o.peaks.axis_accel.x(), o.peaks.axis_accel.y(),
              o.peaks.axis_accel.z(), o.peaks.axis_jerk.x(), o.peaks.axis_jerk.y(), o.peaks.axis_jerk.z(),
              o.proj.chord_error, o.proj.off_path, o.duration, o.lower_bound, o.duration / o.lower_bound);
  return o;
}

// Floating-point noise of finite differences of positions printed to 1e-9 mm, and of the arc
// length found by projecting them onto the sampled exact path.
void expect_peaks_within_limits(const Peaks& peaks, double feed) {
  EXPECT_LE(peaks.speed, std::min(feed, lim.max_feed_mm_s) * (1 + 1e-6));
  EXPECT_LE(peaks.accel, lim.max_accel_mm_s2 * (1 + 1e-3));
  EXPECT_LE(peaks.jerk, lim.max_jerk_mm_s3 * (1 + 1e-3));
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_LE(peaks.axis_speed[static_cast<int>(i)], lim.axes[i].max_velocity * (1 + 1e-6)) << "axis " << i;
    EXPECT_LE(peaks.axis_accel[static_cast<int>(i)], lim.axes[i].max_accel * (1 + 1e-3)) << "axis " << i;
  }
}

// G64 without P rounds the programmed corners within the machine's blend tolerance: only there do
// the setpoints leave the exact path, and cut it by more than the chord tolerance.
void expect_within_limits(const Outcome& o, double feed) {
  const double blend = machine.interpreter.blend_tolerance_mm;
  EXPECT_LT(o.proj.off_path, blend + 1e-6);
  EXPECT_LE(o.proj.chord_error, lim.tolerance_mm + blend);
  EXPECT_LE(o.meter_chord_error, lim.tolerance_mm * (1 + 1e-9));
  expect_peaks_within_limits(o.peaks, feed);
  EXPECT_LT(o.duration / o.lower_bound, 1.15);
}

TEST(NurbsPlanLimits, PaperCircleAsG06_2) {
  const std::string program =
      "G21 G90 G17 G64 G54\nG1 X200 Y0 F2400\n"
      "G06.2 P3 K0 X200 Y0 Z0 R1\nK0 X200 Y200 R0.5\nK0 X-200 Y200 R0.5\nK0.25 X-200 Y0 R1\n"
      "K0.5 X-200 Y-200 R0.5\nK0.5 X200 Y-200 R0.5\nK0.75 X200 Y0 R1\nK1\nK1\nK1\nM2\n";
  ExactPath exact;
  add_line(exact, {0, 0, 0}, {200, 0, 0}, 40);
  exact.limit_last(corner_cap({1, 0, 0}, {0, 1, 0}, 200));
  add_arc(exact, {0, 0, 0}, 200, 0, 2 * M_PI, 40);
  expect_within_limits(plan_and_measure("paper-circle", program, exact), 40);
}

// The corner of legs a -> c -> b rounded by the widest circular arc within P of it: tangent to both
// legs, its midpoint P from the corner. No path within P of the corner turns with a larger radius,
// so its speed caps bound any blend's from above, and the time along it bounds the time from below.
void add_rounded_corner(ExactPath& path, const Vector3d& a, const Vector3d& c, const Vector3d& b, double P, double feed) {
  const Vector3d t_in = (c - a).normalized(), t_out = (b - c).normalized();
  const double half = std::acos(std::clamp(-t_in.dot(t_out), -1.0, 1.0)) / 2;  // half the angle between the legs
  const double r = P * std::sin(half) / (1 - std::sin(half));
  const Vector3d p0 = c - r / std::tan(half) * t_in;
  const Vector3d from = path.points.empty() ? a : path.points.back();  // a copy: add_line grows path
  add_line(path, from, p0, feed);
  const Vector3d n = (t_out - t_in).normalized();  // towards the centre
  const Vector3d centre = c + r / std::sin(half) * n;
  const double sweep = M_PI - 2 * half;
  const Vector3d u0 = (p0 - centre) / r, w = t_in;  // at angle 0 the arc is at p0 heading along t_in
  const int m = std::max(1, static_cast<int>(std::ceil(sweep * r / ds)));
  for (int i = 1; i <= m; ++i) {
    const double phi = sweep * i / m;
    path.add(centre + r * (std::cos(phi) * u0 + std::sin(phi) * w), curve_cap(1 / r, std::cos(phi) * w - std::sin(phi) * u0, feed));
  }
}

TEST(NurbsPlanLimits, SquareWithG64Corners) {
  const double P = 0.05;
  const std::string program = "G21 G90 G17 G64 P0.05 G54\nG1 X100 F6000\nY100\nX0\nY0\nM2\n";
  const std::vector<Vector3d> c{{0, 0, 0}, {100, 0, 0}, {100, 100, 0}, {0, 100, 0}, {0, 0, 0}};
  ExactPath rounded;
  for (std::size_t i = 1; i < 4; ++i) add_rounded_corner(rounded, c[i - 1], c[i], c[i + 1], P, 100);
  const Vector3d last_tangent_point = rounded.points.back();
  add_line(rounded, last_tangent_point, c[4], 100);

  const auto dir = temp_dir("limits");
  const std::string ngc = write_file(dir / "square.ngc", program);
  const std::string csv = (dir / "square.csv").string();
  const RunResult r = run_nurbs_plan(ngc + " --machine " + NURBSD_GANTRY_TOML + " --csv " + csv + " --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const Trace tr = read_trace(csv);
  const Vector3d start = machine.interpreter.start_mm;
  std::vector<Vector3d> p{start};
  p.insert(p.end(), tr.p.begin(), tr.p.end());
  // The blend deviation: every setpoint within P of the programmed square, every corner within P of
  // the setpoints' polyline (its chords lie inside the blend by up to the chord tolerance), and P
  // used: no corner is cut by less than 0.9 P.
  const auto to_polyline = [](const Vector3d& x, const std::vector<Vector3d>& poly) {
    double d = 1e300;
    for (std::size_t i = 0; i + 1 < poly.size(); ++i) d = std::min(d, distance_to_segment(x, poly[i], poly[i + 1]));
    return d;
  };
  double off_square = 0.0;
  for (const Vector3d& x : p) off_square = std::max(off_square, to_polyline(x, c));
  EXPECT_LE(off_square, P * (1 + 1e-9));
  for (std::size_t i = 1; i < 4; ++i) {
    const double cut = to_polyline(c[i], p);
    EXPECT_LE(cut, P + lim.tolerance_mm) << "corner " << i;
    EXPECT_GE(cut, 0.9 * P) << "corner " << i;
  }
  // The chord error against the geometry the setpoints follow (lines and blends), as nurbs-plan
  // measures it from the exact curves.
  EXPECT_LE(meter_chord_error(r.out), lim.tolerance_mm * (1 + 1e-9));
  const Peaks peaks = measure(tr, start, chord_lengths(tr, start), lim.cycle_s);
  expect_peaks_within_limits(peaks, 100);
  const double lower = lower_bound_time(rounded, lim.max_accel_mm_s2);
  std::printf("[ square P0.05 ] %zu setpoints; off the square %.6f mm, corners cut by %.6f %.6f %.6f mm; peak speed %.3f, "
              "accel %.3f, jerk %.1f; axis accel %.3f %.3f; time %.4f s / lower bound %.4f s = %.4f\n",
              tr.t.size(), off_square, to_polyline(c[1], p), to_polyline(c[2], p), to_polyline(c[3], p), peaks.speed,
              peaks.accel, peaks.jerk, peaks.axis_accel.x(), peaks.axis_accel.y(), tr.t.back(), lower, tr.t.back() / lower);
  EXPECT_LT(tr.t.back() / lower, 1.15);
}

TEST(NurbsPlanLimits, DensePolylineCircle) {
  // Radius 50 mm through the start point, in chords of 0.01 mm, at full feed.
  const double r = 50;
  const int n = static_cast<int>(std::ceil(2 * M_PI * r / 0.01));
  std::ostringstream program;
  program.precision(10);
  program << "G21 G90 G17 G64 G54\nG1 F15000\n";
  std::vector<Vector3d> v;
  for (int i = 0; i <= n; ++i) {
    const double phi = 2 * M_PI * i / n;
    v.emplace_back(r * std::sin(phi), r - r * std::cos(phi), 0);
    if (i > 0) program << "X" << std::fixed << v.back().x() << " Y" << v.back().y() << "\n";
  }
  program << "M2\n";
  ExactPath exact;
  for (int i = 0; i < n; ++i) {
    add_line(exact, v[i], v[i + 1], 250);
    if (i + 1 < n) exact.limit_last(corner_cap((v[i + 1] - v[i]).normalized(), (v[i + 2] - v[i + 1]).normalized(), (v[i + 1] - v[i]).norm()));
  }
  expect_within_limits(plan_and_measure("polyline-circle", program.str(), exact), 250);
}

TEST(NurbsPlanLimits, LinesArcsAndNurbsMixed) {
  // Tangent joins throughout but for the last corner: line, G3, cubic G06.2, line, G3, line, corner, line.
  const std::string program =
      "G21 G90 G17 G64 G54\nG1 X50 F6000\nG3 X100 Y50 I0 J50\n"
      "G06.2 P4 K0 X100 Y50 Z0\nK0 X100 Y80\nK0 X80 Y110\nK0 X50 Y110\nK1\nK1\nK1\nK1\n"
      "G1 X0\nG3 X-20 Y90 I0 J-20\nG1 Y0\nX0\nM2\n";
  ExactPath exact;
  add_line(exact, {0, 0, 0}, {50, 0, 0}, 100);
  add_arc(exact, {50, 50, 0}, 50, -M_PI / 2, 0, 100);
  add_bezier(exact, {Vector3d(100, 50, 0), Vector3d(100, 80, 0), Vector3d(80, 110, 0), Vector3d(50, 110, 0)}, 100);
  add_line(exact, {50, 110, 0}, {0, 110, 0}, 100);
  add_arc(exact, {0, 90, 0}, 20, M_PI / 2, M_PI, 100);
  add_line(exact, {-20, 90, 0}, {-20, 0, 0}, 100);
  exact.limit_last(corner_cap({0, -1, 0}, {1, 0, 0}, 20));
  add_line(exact, {-20, 0, 0}, {0, 0, 0}, 100);
  expect_within_limits(plan_and_measure("mix", program, exact), 100);
}

}  // namespace
}  // namespace nurbsd::test
