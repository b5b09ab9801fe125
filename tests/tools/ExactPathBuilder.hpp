#pragma once
// The exact geometry of a test program, sampled densely, each sample with the speed cap the issue
// states for it, written out here again from the formulas (not from the planner's code): the
// feed, each axis's speed through the tangent, the chord-error theorem, the centripetal limit with
// what the axes leave next to full tangential acceleration, the path's turning jerk v^3 k^2 <= J,
// each axis's jerk with the path at full J and A, the corner rule of JunctionSpeedLimit, and, where
// two pieces join, the step of k n taken within one cycle: v^2 |d(k n)_i| / T <= J_i - |t_i| J.
// Test-only; the caps feed the lower bound on the time (SetpointTrace's lower_bound_time).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>

#include "SetpointTrace.hpp"
#include "planner/limits/MotionLimits.hpp"

namespace nurbsd::test {

class ExactPathBuilder {
 public:
  explicit ExactPathBuilder(const planner::MotionLimits& limits, double ds = 0.002) : lim_(limits), ds_(ds) {}

  ExactPath& path() { return path_; }

  double line_cap(const Eigen::Vector3d& dir, double feed) const {
    double v = std::min(feed, lim_.max_feed_mm_s);
    for (int i = 0; i < 3; ++i)
      if (std::abs(dir[i]) > 0) v = std::min(v, axis(i).max_velocity / std::abs(dir[i]));
    return v;
  }

  // A plane curve of curvature k, unit tangent dir and unit normal n; (k n)' taken as a circle's,
  // -k^2 t, unless turning_rate_known is false (then that term is left out: a larger cap, so the
  // lower bound stays a lower bound).
  double curve_cap(double k, const Eigen::Vector3d& dir, const Eigen::Vector3d& n, double feed,
                   bool turning_rate_known = true) const {
    double v = line_cap(dir, feed);
    if (k <= 0) return v;
    const double d = lim_.tolerance_mm, T = lim_.cycle_s, a = lim_.max_accel_mm_s2, J = lim_.max_jerk_mm_s3;
    v = std::min(v, std::min(M_PI / k, 2 * std::sqrt(d * (2 / k - d))) / T);
    const double ax = std::min(axis(0).max_accel, axis(1).max_accel);
    v = std::min(v, std::sqrt(std::min(a, std::sqrt(ax * ax - a * a)) / k));
    v = std::min(v, std::cbrt(J / (k * k)));
    for (int i = 0; i < 3; ++i) v = axis_jerk_cap(v, i, k, std::abs(dir[i]), std::abs(n[i]), turning_rate_known);
    return v;
  }

  // The largest speed up to v with |t_i| J + 3 k |n_i| A v + k^2 |t_i| v^3 <= J_i (the last term
  // only when known), by bisection on the increasing cubic.
  double axis_jerk_cap(double v, int i, double k, double t_i, double n_i, bool turning_rate_known = true) const {
    const double Ji = axis(i).max_jerk;
    if (!std::isfinite(Ji)) return v;
    const double c0 = t_i * lim_.max_jerk_mm_s3, c1 = 3 * k * n_i * lim_.max_accel_mm_s2,
                 c3 = turning_rate_known ? k * k * t_i : 0.0;
    auto f = [&](double s) { return c0 + c1 * s + c3 * s * s * s - Ji; };
    if (f(v) <= 0) return v;
    double lo = 0, hi = v;
    for (int it = 0; it < 100; ++it) (f(0.5 * (lo + hi)) <= 0 ? lo : hi) = 0.5 * (lo + hi);
    return hi;  // the upper end: a cap no smaller than the true one
  }

  // The corner rule of JunctionSpeedLimit (the planner's velocity limit at a kink).
  double corner_cap(const Eigen::Vector3d& t_in, const Eigen::Vector3d& t_out, double shorter) const {
    const Eigen::Vector3d turn = t_out - t_in;
    if (turn.norm() < 1e-7) return 1e300;
    const double T = lim_.cycle_s;
    double v = 2 * lim_.tolerance_mm / (T * 0.5 * turn.norm());
    if (shorter >= lim_.max_feed_mm_s * T) v = std::min(v, lim_.max_jerk_mm_s3 * T * T / turn.norm());
    for (int i = 0; i < 3; ++i)
      if (std::abs(turn[i]) > 1e-15)
        v = std::min({v, axis(i).max_accel * T / std::abs(turn[i]), std::sqrt(axis(i).max_accel * shorter / std::abs(turn[i]))});
    // Each axis's velocity steps by v_hi |dT_i| (v_hi = v + A T); where the next kink may fall within
    // the three cycles of one third difference (l < 3 v_hi T) it keeps a share l / (6 v_hi T) of what the
    // path's jerk leaves of J_i: the kinks of any span then add up to at most all of it.
    for (int i = 0; i < 3; ++i) {
      const double step = std::abs(turn[i]), rest = axis(i).max_jerk - std::max(std::abs(t_in[i]), std::abs(t_out[i])) * lim_.max_jerk_mm_s3;
      if (step < 1e-15 || !std::isfinite(rest)) continue;
      double w = rest * T * T / step;
      if (w > shorter / (3 * T)) w = std::max(shorter / (3 * T), std::sqrt(rest * T * shorter / (6 * step)));
      v = std::min(v, w - lim_.max_accel_mm_s2 * T);
    }
    return v < lim_.max_accel_mm_s2 * T ? 0.0 : v;
  }

  void line(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double feed) {
    const Eigen::Vector3d dir = (b - a).normalized();
    join(dir, Eigen::Vector3d::Zero(), dir, Eigen::Vector3d::Zero());
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / ds_)));
    for (int i = path_.points.empty() ? 0 : 1; i <= n; ++i) path_.add(a + (b - a) * (double(i) / n), line_cap(dir, feed));
  }

  // Arc in XY about centre from angle phi0 to phi1 (signed sweep).
  void arc(const Eigen::Vector3d& centre, double r, double phi0, double phi1, double feed) {
    const int n = std::max(1, static_cast<int>(std::ceil(std::abs(phi1 - phi0) * r / ds_)));
    const double sense = phi1 > phi0 ? 1.0 : -1.0;
    auto tangent = [&](double phi) { return Eigen::Vector3d(sense * Eigen::Vector3d(-std::sin(phi), std::cos(phi), 0)); };
    auto bend = [&](double phi) { return Eigen::Vector3d(-Eigen::Vector3d(std::cos(phi), std::sin(phi), 0) / r); };
    join(tangent(phi0), bend(phi0), tangent(phi1), bend(phi1));
    for (int i = path_.points.empty() ? 0 : 1; i <= n; ++i) {
      const double phi = phi0 + (phi1 - phi0) * i / n;
      const Eigen::Vector3d radial(std::cos(phi), std::sin(phi), 0);
      const Eigen::Vector3d dir = sense * Eigen::Vector3d(-std::sin(phi), std::cos(phi), 0);
      path_.add(centre + r * radial, curve_cap(1 / r, dir, -radial, feed));
    }
  }

  // Cubic Bezier (a clamped non-rational cubic NURBS with one span), sampled by Bernstein form.
  void bezier(const std::array<Eigen::Vector3d, 4>& P, double feed) {
    auto at = [&](double u, int order) {
      const double v = 1 - u;
      if (order == 0) return Eigen::Vector3d(v * v * v * P[0] + 3 * u * v * v * P[1] + 3 * u * u * v * P[2] + u * u * u * P[3]);
      if (order == 1) return Eigen::Vector3d(3 * (v * v * (P[1] - P[0]) + 2 * u * v * (P[2] - P[1]) + u * u * (P[3] - P[2])));
      return Eigen::Vector3d(6 * (v * (P[2] - 2 * P[1] + P[0]) + u * (P[3] - 2 * P[2] + P[1])));
    };
    auto frame = [&](double u, Eigen::Vector3d& t, Eigen::Vector3d& kn) {
      const Eigen::Vector3d d1 = at(u, 1), d2 = at(u, 2);
      t = d1.normalized();
      kn = (d2 - d2.dot(t) * t) / d1.squaredNorm();
    };
    Eigen::Vector3d t0, kn0, t1, kn1;
    frame(0, t0, kn0);
    frame(1, t1, kn1);
    join(t0, kn0, t1, kn1);
    const double polygon = (P[1] - P[0]).norm() + (P[2] - P[1]).norm() + (P[3] - P[2]).norm();
    const int n = static_cast<int>(std::ceil(polygon / ds_));
    for (int i = 1; i <= n; ++i) {
      const double u = double(i) / n;
      const Eigen::Vector3d d1 = at(u, 1), d2 = at(u, 2);
      const double k = d1.cross(d2).norm() / std::pow(d1.norm(), 3);
      const Eigen::Vector3d t = d1.normalized();
      Eigen::Vector3d normal = d2 - d2.dot(t) * t;
      normal = normal.norm() > 0 ? Eigen::Vector3d(normal.normalized()) : Eigen::Vector3d::Zero();
      path_.add(at(u, 0), curve_cap(k, t, normal, feed, false));
    }
  }

  void limit_last(double v) { path_.limit_last(v); }

 private:
  // Where a piece starting with tangent t0 and k n kn0 meets the last one; then remembers its end.
  void join(const Eigen::Vector3d& t0, const Eigen::Vector3d& kn0, const Eigen::Vector3d& t1, const Eigen::Vector3d& kn1) {
    if (!path_.points.empty())
      for (int i = 0; i < 3; ++i) {
        const double step = std::abs(kn0[i] - end_kn_[i]);
        const double rest = axis(i).max_jerk - std::max(std::abs(t0[i]), std::abs(end_t_[i])) * lim_.max_jerk_mm_s3;
        if (step > 0 && std::isfinite(rest)) path_.limit_last(std::sqrt(std::max(0.0, rest) * lim_.cycle_s / step));
      }
    end_t_ = t1;
    end_kn_ = kn1;
  }

  const planner::AxisLimit& axis(int i) const { return lim_.axes[static_cast<std::size_t>(i)]; }

  planner::MotionLimits lim_;
  double ds_;
  ExactPath path_;
  Eigen::Vector3d end_t_ = Eigen::Vector3d::Zero(), end_kn_ = Eigen::Vector3d::Zero();
};

}  // namespace nurbsd::test
