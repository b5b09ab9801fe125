#include "planner/limits/CurveSpeedLimit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/geometry/DerivativesBeside.hpp"
#include "planner/limits/AxisJerkLimit.hpp"
#include "planner/limits/CentripetalLimit.hpp"
#include "planner/limits/ChordErrorLimit.hpp"
#include "planner/limits/JunctionSpeedLimit.hpp"

namespace nurbsd::planner {

namespace {

constexpr int min_samples = 5;  // per interval, ends included
constexpr int max_samples = 4097;
constexpr double share_margin = 0.01;  // what the frame may turn between samples, at most

// Largest |T_i| and largest sqrt(T_i^2 + N_i^2) per axis over [u0, u1], from samples widened by
// how far the frame can turn between them (k_max times half the sample spacing). Samples are close
// enough for that widening to stay about share_margin: one interval of an arc can be a whole turn,
// and a fixed five samples then widened every axis's share to 1 (a 50 mm circle in XY held to Z's
// speed limit).
struct AxisShares {
  std::array<double, 3> tangent{};
  std::array<double, 3> plane{};  // of the osculating plane: what the acceleration can load
};

AxisShares axis_shares(const Curve& curve, const ArcLengthInterval& in) {
  AxisShares shares;
  const double turn = in.k_max * (in.s1 - in.s0);
  const int samples = static_cast<int>(std::clamp(std::ceil(turn / share_margin) + 1.0, double(min_samples), double(max_samples)));
  const double margin = turn / (samples - 1);
  for (int j = 0; j < samples; ++j) {
    const double u = in.u0 + (in.u1 - in.u0) * j / (samples - 1);
    const CurveDerivatives d = curve.derivatives(u, 2);
    const double speed = d.d1.norm();
    if (!(speed > 0.0)) continue;
    const Eigen::Vector3d t = d.d1 / speed;
    Eigen::Vector3d n = d.d2 - d.d2.dot(t) * t;
    const double n_norm = n.norm();
    n = n_norm > 1e-12 * d.d2.norm() && n_norm > 0.0 ? Eigen::Vector3d(n / n_norm) : Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < 3; ++i) {
      shares.tangent[i] = std::max(shares.tangent[i], std::abs(t[i]));
      shares.plane[i] = std::max(shares.plane[i], std::hypot(t[i], n[i]));
    }
  }
  for (std::size_t i = 0; i < 3; ++i) {
    shares.tangent[i] = std::min(1.0, shares.tangent[i] + margin);
    shares.plane[i] = std::min(1.0, shares.plane[i] + margin);
  }
  return shares;
}

// At a breakpoint inside the curve (a knot of a quadratic NURBS is C1 only) the curvature can step:
// the intervals on either side get the jerk bound of that step, as a tangent join between two curves
// does (curvature_step_speed_limit). The two sides are evaluated a hair off the knot, further in where
// C'(u) = 0 there (a repeated control point: DerivativesBeside).
void limit_curvature_steps(const ArcLengthTable& table, const MotionLimits& limits, std::vector<SpeedLimitInterval>& out) {
  const auto& intervals = table.intervals();
  const Curve& curve = table.curve();
  const double hair = 1e-9 * (curve.u_end() - curve.u_begin());
  for (std::size_t k = 0; k + 1 < intervals.size(); ++k) {
    if (intervals[k].span == intervals[k + 1].span) continue;
    const double u = intervals[k].u1;
    const double v = curvature_step_speed_limit(arc_length_derivatives(derivatives_beside(curve, u, intervals[k].u0, hair)),
                                                arc_length_derivatives(derivatives_beside(curve, u, intervals[k + 1].u1, hair)),
                                                limits);
    out[k].v_max = std::min(out[k].v_max, v);
    out[k + 1].v_max = std::min(out[k + 1].v_max, v);
  }
}

}  // namespace

std::vector<SpeedLimitInterval> curve_speed_limits(const ArcLengthTable& table, const MotionLimits& limits) {
  const double inf = std::numeric_limits<double>::infinity();
  const ChordErrorLimit chord(limits.cycle_s, limits.tolerance_mm);
  const double a_t = limits.max_accel_mm_s2;
  std::vector<SpeedLimitInterval> out;
  out.reserve(table.intervals().size());
  for (const ArcLengthInterval& in : table.intervals()) {
    const AxisShares shares = axis_shares(table.curve(), in);
    double v = inf;
    double a_n = limits.max_accel_mm_s2;
    for (std::size_t i = 0; i < 3; ++i) {
      const AxisLimit& axis = limits.axes[i];
      if (shares.tangent[i] > 0.0) v = std::min(v, axis.max_velocity / shares.tangent[i]);
      // |a_i| <= |a| * plane_i and |a|^2 = a_t^2 + a_n^2 (tangential and normal are orthogonal).
      if (shares.plane[i] > 0.0 && std::isfinite(axis.max_accel)) {
        const double total = axis.max_accel / shares.plane[i];
        a_n = std::min(a_n, std::sqrt(std::max(0.0, total * total - a_t * a_t)));
      }
    }
    if (in.k_max > 0.0) {
      v = std::min(v, axis_jerk_speed_limit(table.curve(), in, limits));
      v = std::min(v, chord.max_speed(in.k_max));
      v = std::min(v, a_n > 0.0 ? CentripetalLimit(a_n).max_speed(in.k_max) : 0.0);
      v = std::min(v, std::cbrt(limits.max_jerk_mm_s3 / (in.k_max * in.k_max)));
    }
    out.push_back({in.s1 - table.intervals().front().s0, v});
  }
  out.back().s_end = table.length();
  limit_curvature_steps(table, limits, out);
  return out;
}

}  // namespace nurbsd::planner
