#include "planner/limits/JunctionSpeedLimit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/geometry/DerivativesBeside.hpp"
#include "planner/limits/KinkSpeedLimit.hpp"

namespace nurbsd::planner {

namespace {

// The largest speed at which the step of k n where the curves meet keeps every axis within its
// jerk: the axis's acceleration steps by v^2 |d(k n)_i| within the cycle that straddles the join,
// a third difference of its positions of at most v^2 |d(k n)_i| / T, next to |t_i| J from the
// path's own jerk at that moment. Lines into arcs and arcs into NURBS have such a step.
double curvature_step_limit(const ArcLengthDerivatives& in, const ArcLengthDerivatives& out, const MotionLimits& limits) {
  return curvature_step_speed_limit(in, out, limits);
}

// Tangent and curvature where a curve starts (at_end false) or ends. A curve whose first or last
// control points coincide (LinuxCNC's G5.2 examples, a piece that ends at a G5.2 corner) has C'(u) = 0
// there: its direction and curvature are the limits from inside (DerivativesBeside).
ArcLengthDerivatives end_derivatives(const Curve& curve, bool at_end) {
  const double u = at_end ? curve.u_end() : curve.u_begin();
  return arc_length_derivatives(derivatives_beside(curve, u, at_end ? curve.u_begin() : curve.u_end(), 0.0));
}

}  // namespace

double curvature_step_speed_limit(const ArcLengthDerivatives& in, const ArcLengthDerivatives& out, const MotionLimits& limits) {
  double v = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < 3; ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    const double step = std::abs(out.curvature[k] - in.curvature[k]);
    const double rest = limits.axes[i].max_jerk - std::max(std::abs(in.tangent[k]), std::abs(out.tangent[k])) * limits.max_jerk_mm_s3;
    if (step > 0.0 && std::isfinite(rest)) v = std::min(v, std::sqrt(std::max(0.0, rest) * limits.cycle_s / step));
  }
  return v;
}

double junction_speed_limit(const ArcLengthTable& from, const ArcLengthTable& to, const MotionLimits& limits) {
  const ArcLengthDerivatives in = end_derivatives(from.curve(), true);
  const ArcLengthDerivatives out = end_derivatives(to.curve(), false);
  const Eigen::Vector3d& t_in = in.tangent;
  const Eigen::Vector3d& t_out = out.tangent;
  const Eigen::Vector3d turn = t_out - t_in;
  const double kink = turn.norm();  // 2 sin(theta/2)
  const double bend = curvature_step_limit(in, out, limits);
  const double cycle = limits.cycle_s;
  // Slower than one cycle of full path acceleration: not worth passing, and a clean stop.
  const double stop_below = limits.max_accel_mm_s2 * cycle;
  if (kink < 1e-7) return !(bend >= stop_below) ? 0.0 : bend;
  const double shorter = std::min(from.length(), to.length());
  const KinkPath path{cycle, limits.max_accel_mm_s2, limits.max_jerk_mm_s3};
  // The chord between the two setpoints around the corner cuts it by at most (v_hi T / 2) sin(theta/2),
  // v_hi = v + A T the fastest the path moves in the cycle that straddles it.
  double v = std::min(bend, 2.0 * limits.tolerance_mm / (cycle * 0.5 * kink) - path.accel * cycle);
  // Among segments shorter than one cycle's step at full feed several kinks may fall in the cycles of
  // one difference, and they do not average out (a short line from rest, two between long moves, CAM
  // chords without fitting): each axis's kink keeps to its share of the jerk (KinkSpeedLimit,
  // `spacing`); the path jerk bound, which takes one kink alone, is left to the axes there.
  const bool one_kink = shorter >= limits.max_feed_mm_s * cycle;
  if (one_kink) v = std::min(v, limits.max_jerk_mm_s3 * cycle * cycle / kink);
  for (std::size_t i = 0; i < 3; ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    const double share = std::abs(turn[k]);
    const AxisLimit& axis = limits.axes[i];
    if (share < 1e-15 || !std::isfinite(axis.max_accel)) continue;
    // Each axis's velocity steps by v |dT_i| between two setpoints; what the path's own acceleration
    // and the curvature on either side add to the same differences is budgeted (KinkSpeedLimit).
    const CoordinateKink step{share, std::max(std::abs(t_in[k]), std::abs(t_out[k])),
                              std::max(std::abs(in.curvature[k]), std::abs(out.curvature[k])), shorter};
    v = std::min({v, kink_speed_limit(step, axis.max_accel, axis.max_jerk, path), std::sqrt(axis.max_accel * shorter / share)});
  }
  // Not a number (a direction that could not be found) is no licence to pass: a stop.
  return !(v >= stop_below) ? 0.0 : v;
}

}  // namespace nurbsd::planner
