// nurbs-curve-demo: the planner core end to end on sample curves. Builds the arc-length table, limits the
// feed by the chord tolerance and the centripetal acceleration, plans a trapezoidal profile, interpolates
// it cycle by cycle, and measures what came out: the cruise feed as arc length between setpoints per
// cycle, the chord error against the exact curve, and the time per cycle.

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "planner/trajectory/BlockInterpolator.hpp"
#include "planner/limits/CentripetalLimit.hpp"
#include "planner/limits/ChordErrorLimit.hpp"
#include "planner/geometry/ReferenceCurves.hpp"
#include "planner/lookahead/TrapezoidalProfile.hpp"

namespace {

using namespace nurbsd::planner;
using Clock = std::chrono::steady_clock;

struct Settings {
  double cycle_hz = 1000.0;
  double feed = 40.0;       // mm/s
  double accel = 100.0;     // mm/s^2
  double tolerance = 0.005; // mm, chord error
  double arc_tolerance = 1e-9;
  std::string curve = "all";
  int progress_steps = 10;
};

double distance_to_segment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

// Largest distance of the exact curve between two setpoints from the chord joining them.
double chord_error(const Curve& curve, double u0, double u1, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  constexpr int samples = 16;
  double worst = 0.0;
  for (int i = 1; i < samples; ++i) worst = std::max(worst, distance_to_segment(curve.point(u0 + (u1 - u0) * i / samples), a, b));
  return worst;
}

// Returns false when a measured number misses its goal.
bool run(const std::string& name, const Nurbs& curve, const Settings& cfg) {
  const double cycle = 1.0 / cfg.cycle_hz;
  fmt::print("\n== {} (degree {}, {} control points, {} knot spans) ==\n", name, curve.degree(), curve.points().size(),
             curve.breakpoints().size() - 1);

  const auto build_start = Clock::now();
  ArcLengthTable::Options table_options;
  table_options.tolerance = cfg.arc_tolerance;
  const ArcLengthTable table(curve, table_options);
  const double build_ms = std::chrono::duration<double, std::milli>(Clock::now() - build_start).count();
  const double k_max = table.max_curvature(0.0, table.length());
  fmt::print("arc-length table: length {:.10f} mm, {} intervals, built in {:.2f} ms; largest curvature {:.6g} 1/mm\n",
             table.length(), table.intervals().size(), build_ms, k_max);

  // One block without lookahead: the whole curve runs at the limit of its tightest interval.
  const double v_chord = ChordErrorLimit(cycle, cfg.tolerance).max_speed(k_max);
  const double v_centripetal = CentripetalLimit(cfg.accel).max_speed(k_max);
  const double feed = std::min({cfg.feed, v_chord, v_centripetal});
  fmt::print("feed: programmed {:.6g} mm/s, chord limit {:.6g} mm/s (d = {} mm at {} Hz), centripetal limit {:.6g} "
             "mm/s -> {:.6g} mm/s\n",
             cfg.feed, v_chord, cfg.tolerance, cfg.cycle_hz, v_centripetal, feed);

  TrapezoidalProfile profile;
  const ProfileResult planned = TrapezoidalProfile::calculate({table.length(), 0.0, 0.0, {feed, cfg.accel, 0.0}}, profile);
  if (!planned.ok()) {
    fmt::print("profile: {}\n", planned.message);
    return false;
  }
  fmt::print("profile: {:.4f} s (accelerate {:.4f} s, cruise {:.4f} s at {:.6g} mm/s, decelerate {:.4f} s)\n",
             profile.duration(), profile.accel_time(), profile.cruise_time(), profile.peak_speed(), profile.decel_time());

  BlockInterpolator interpolator(table, profile, {cycle, 0.0, {}});
  const double cruise_from = profile.accel_time();
  const double cruise_to = profile.accel_time() + profile.cruise_time();
  double previous_u = curve.u_begin();
  double previous_s = 0.0;
  double previous_t = 0.0;
  Eigen::Vector3d previous_point = curve.point(previous_u);
  double worst_feed = 0.0;
  double worst_chord = 0.0;
  std::vector<double> cycle_ns;  // wall time per cycle: shared cores preempt some, so the median counts
  cycle_ns.reserve(static_cast<std::size_t>(profile.duration() / cycle) + 2);
  std::size_t cruise_cycles = 0;
  int next_report = 1;
  while (!interpolator.done()) {
    const auto t0 = Clock::now();
    const Setpoint sp = interpolator.next();
    const double ns = std::chrono::duration<double, std::nano>(Clock::now() - t0).count();
    cycle_ns.push_back(ns);

    const double s = table.reference_length_at(sp.u);
    if (previous_t >= cruise_from && sp.t <= cruise_to) {
      worst_feed = std::max(worst_feed, std::abs((s - previous_s) / cycle - feed) / feed);
      ++cruise_cycles;
    }
    worst_chord = std::max(worst_chord, chord_error(curve, previous_u, sp.u, previous_point, sp.point));
    if (sp.path.s >= next_report * table.length() / cfg.progress_steps || sp.last) {
      fmt::print("  t {:8.3f} s  s {:10.4f} mm  v {:8.3f} mm/s  at ({:9.4f}, {:9.4f}, {:9.4f})\n", sp.t, sp.path.s,
                 sp.path.v, sp.point.x(), sp.point.y(), sp.point.z());
      ++next_report;
    }
    previous_u = sp.u;
    previous_s = s;
    previous_t = sp.t;
    previous_point = sp.point;
  }

  std::sort(cycle_ns.begin(), cycle_ns.end());
  const double median_ns = cycle_ns[cycle_ns.size() / 2];
  const double p99_ns = cycle_ns[cycle_ns.size() * 99 / 100];
  const bool feed_ok = cruise_cycles == 0 || worst_feed < 1e-6;
  const bool chord_ok = worst_chord <= cfg.tolerance;
  fmt::print("summary: {} cycles at {} Hz; cruise feed {:.6g} mm/s over {} cycles, worst deviation {:.3e} relative "
             "({}); max chord error {:.3e} mm of {} mm ({}); time per cycle median {:.0f} ns, 99% {:.0f} ns, max {:.0f} ns\n",
             interpolator.cycles(), cfg.cycle_hz, feed, cruise_cycles, worst_feed, feed_ok ? "ok" : "ABOVE 1e-6",
             worst_chord, cfg.tolerance, chord_ok ? "ok" : "ABOVE TOLERANCE", median_ns, p99_ns, cycle_ns.back());
  return feed_ok && chord_ok;
}

}  // namespace

int main(int argc, char** argv) {
  Settings cfg;
  CLI::App app{"Interpolates sample NURBS curves with the nurbsd planner core and measures feed and chord error"};
  app.add_option("--cycle-hz", cfg.cycle_hz, "interpolation cycle rate, Hz")->check(CLI::PositiveNumber);
  app.add_option("--feed", cfg.feed, "programmed feed, mm/s")->check(CLI::PositiveNumber);
  app.add_option("--accel", cfg.accel, "path and centripetal acceleration limit, mm/s^2")->check(CLI::PositiveNumber);
  app.add_option("--tolerance", cfg.tolerance, "chord error tolerance d, mm")->check(CLI::PositiveNumber);
  app.add_option("--arc-tolerance", cfg.arc_tolerance, "arc-length table tolerance, mm")->check(CLI::PositiveNumber);
  app.add_option("--curve", cfg.curve, "which curve")->check(CLI::IsMember({"all", "circle", "rational-cubic"}));
  app.add_option("--progress", cfg.progress_steps, "progress lines per curve")->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);

  fmt::print("nurbs-curve-demo: {} Hz, feed {} mm/s, accel {} mm/s^2, chord tolerance {} mm\n", cfg.cycle_hz, cfg.feed,
             cfg.accel, cfg.tolerance);
  bool ok = true;
  try {
    if (cfg.curve == "all" || cfg.curve == "circle") ok &= run("paper circle (Yang & Red, Table III)", yang_red_circle(), cfg);
    if (cfg.curve == "all" || cfg.curve == "rational-cubic")
      ok &= run("rational cubic, weights 0.2..5", sample_rational_cubic(), cfg);
  } catch (const std::exception& e) {
    fmt::print(stderr, "nurbs-curve-demo: {}\n", e.what());
    return 2;
  }
  fmt::print("\n{}\n", ok ? "all measurements within their goals" : "SOME MEASUREMENTS MISSED THEIR GOALS");
  return ok ? 0 : 1;
}
