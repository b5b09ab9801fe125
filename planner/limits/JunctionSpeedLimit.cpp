#include "planner/limits/JunctionSpeedLimit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/limits/AxisJerkLimit.hpp"

namespace nurbsd::planner {

namespace {

// The largest speed at which the step of k n where the curves meet keeps every axis within its
// jerk: the axis's acceleration steps by v^2 |d(k n)_i| within the cycle that straddles the join,
// a third difference of its positions of at most v^2 |d(k n)_i| / T, next to |t_i| J from the
// path's own jerk at that moment. Lines into arcs and arcs into NURBS have such a step.
double curvature_step_limit(const ArcLengthTable& from, const ArcLengthTable& to, const MotionLimits& limits) {
  double v = std::numeric_limits<double>::infinity();
  if (std::none_of(limits.axes.begin(), limits.axes.end(), [](const AxisLimit& a) { return std::isfinite(a.max_jerk); }))
    return v;
  const ArcLengthDerivatives in = arc_length_derivatives(from.curve().derivatives(from.curve().u_end(), 3));
  const ArcLengthDerivatives out = arc_length_derivatives(to.curve().derivatives(to.curve().u_begin(), 3));
  for (std::size_t i = 0; i < 3; ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    const double step = std::abs(out.curvature[k] - in.curvature[k]);
    const double rest = limits.axes[i].max_jerk - std::max(std::abs(in.tangent[k]), std::abs(out.tangent[k])) * limits.max_jerk_mm_s3;
    if (step > 0.0 && std::isfinite(rest)) v = std::min(v, std::sqrt(std::max(0.0, rest) * limits.cycle_s / step));
  }
  return v;
}

}  // namespace

double junction_speed_limit(const ArcLengthTable& from, const ArcLengthTable& to, const MotionLimits& limits) {
  const double inf = std::numeric_limits<double>::infinity();
  const Eigen::Vector3d t_in = from.curve().derivatives(from.curve().u_end(), 1).d1.normalized();
  const Eigen::Vector3d t_out = to.curve().derivatives(to.curve().u_begin(), 1).d1.normalized();
  const Eigen::Vector3d turn = t_out - t_in;
  const double kink = turn.norm();  // 2 sin(theta/2)
  const double bend = curvature_step_limit(from, to, limits);
  if (kink < 1e-7) return bend < limits.max_accel_mm_s2 * limits.cycle_s ? 0.0 : bend;
  const double cycle = limits.cycle_s;
  const double shorter = std::min(from.length(), to.length());
  double v = std::min(bend, 2.0 * limits.tolerance_mm / (cycle * 0.5 * kink));
  // Among segments shorter than one cycle's step at full feed several kinks fall in each cycle and
  // the setpoints average them (CAM output rounded to 1e-4 mm kinks at every point): the one-kink
  // jerk bound does not describe that motion, the acceleration bounds below still do.
  if (shorter >= limits.max_feed_mm_s * cycle) v = std::min(v, limits.max_jerk_mm_s3 * cycle * cycle / kink);
  for (std::size_t i = 0; i < 3; ++i) {
    const double share = std::abs(turn[i]);
    const double a = limits.axes[i].max_accel;
    if (share < 1e-15 || !std::isfinite(a)) continue;
    v = std::min({v, a * cycle / share, std::sqrt(a * shorter / share)});
  }
  // Past one kink the path jerk bound above keeps every axis too (|dT_i| <= |dT|, J < J_i). Kinks
  // closer than one cycle's step act as a curve of curvature k = |dT| / l whose k n is about dT / l
  // and, like a circle's, (k n)' = -k^2 t.
  if (shorter < limits.max_feed_mm_s * cycle) {
    for (std::size_t i = 0; i < 3; ++i) {
      const auto k = static_cast<Eigen::Index>(i);
      const double share = std::abs(turn[k]);
      if (share < 1e-15 || !std::isfinite(limits.axes[i].max_jerk)) continue;
      const double tangent = std::max(std::abs(t_in[k]), std::abs(t_out[k])), curvature = kink / shorter;
      const AxisJerkShare bent{tangent, share / shorter, curvature * curvature * tangent};
      v = std::min(v, axis_jerk_speed_limit(bent, limits.max_accel_mm_s2, limits.max_jerk_mm_s3, limits.axes[i].max_jerk));
    }
  }
  // Slower than one cycle of full path acceleration: not worth passing, and a clean stop.
  return v < limits.max_accel_mm_s2 * cycle ? 0.0 : v;
}

}  // namespace nurbsd::planner
