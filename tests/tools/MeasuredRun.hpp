#pragma once
// One nurbs-plan CSV measured against the exact path and checked against the machine's limits:
// what every nurbs-plan limits test asserts. Test-only.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <string>
#include <vector>

#include "SetpointTrace.hpp"
#include "planner/limits/MotionLimits.hpp"

namespace nurbsd::test {

// Cycles of the per-axis jerk's third differences (axis_jerk_over says why).
constexpr int jerk_cycles = 4;

struct MeasuredRun {
  double blend_mm = 0.0;  // G64 rounds corners within this: only there may setpoints leave the exact path
  Trace trace;
  Projection proj;
  Peaks peaks;
  Eigen::Vector3d axis_jerk = Eigen::Vector3d::Zero();  // over jerk_cycles
};

// Arc length along the setpoints themselves (the start first): where G64 rounds a programmed corner
// the setpoints leave the exact path, so their projection onto it is no arc length there; between
// setpoints the chord is the path to within (v T k)^2 / 24 of its length.
inline std::vector<double> chord_lengths(const Trace& tr, const Eigen::Vector3d& start) {
  std::vector<double> s{0.0};
  Eigen::Vector3d at = start;
  for (const Eigen::Vector3d& p : tr.p) s.push_back(s.back() + (p - at).norm()), at = p;
  return s;
}

inline MeasuredRun measure_run(const std::string& csv, const Eigen::Vector3d& start, const ExactPath& exact,
                               const planner::MotionLimits& lim, double blend_mm) {
  MeasuredRun m;
  m.blend_mm = blend_mm;
  m.trace = read_trace(csv);
  m.proj = project(m.trace, start, exact, lim.max_feed_mm_s * lim.cycle_s);
  // On the exact path its projection gives the arc length to the CSV's digits; in a blend only the chords do.
  m.peaks = measure(m.trace, start, blend_mm > 0 ? chord_lengths(m.trace, start) : m.proj.s, lim.cycle_s);
  m.axis_jerk = axis_jerk_over(m.trace, start, jerk_cycles, lim.cycle_s);
  return m;
}

// Floating-point noise of finite differences of positions printed to 1e-9 mm, and of the arc
// length found by projecting them onto the sampled exact path.
inline void expect_within_limits(const MeasuredRun& r, const planner::MotionLimits& lim, double v_max) {
  EXPECT_LT(r.proj.off_path, r.blend_mm + 1e-6);  // on the programmed geometry but in blended corners
  EXPECT_LE(r.proj.chord_error, lim.tolerance_mm * (1 + 1e-9) + r.blend_mm);
  EXPECT_LE(r.peaks.speed, std::min(v_max, lim.max_feed_mm_s) * (1 + 1e-6));
  EXPECT_LE(r.peaks.accel, lim.max_accel_mm_s2 * (1 + 1e-3));
  EXPECT_LE(r.peaks.jerk, lim.max_jerk_mm_s3 * (1 + 1e-3));
  for (std::size_t i = 0; i < 3; ++i) {
    const auto k = static_cast<int>(i);
    EXPECT_LE(r.peaks.axis_speed[k], lim.axes[i].max_velocity * (1 + 1e-6)) << "axis " << i;
    EXPECT_LE(r.peaks.axis_accel[k], lim.axes[i].max_accel * (1 + 1e-3)) << "axis " << i;
    EXPECT_LE(r.axis_jerk[k], lim.axes[i].max_jerk * (1 + 1e-3)) << "axis " << i;
  }
}

}  // namespace nurbsd::test
