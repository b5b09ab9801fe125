// Per-axis jerk along a path: the arc-length derivatives t, k n, (k n)' against closed forms (arcs
// in each plane, the paper's rational circle) and finite differences (a 3-D cubic); the speed
// limit against its cubic solved here by bisection; and curve_speed_limits on lines, arcs in each
// plane and a NURBS, where at every point of every interval the axis jerk with the path at full
// J and A, |t_i| J + 3 |(k n)_i| A v + |(k n)'_i| v^3, computed from the closed form, stays within
// J_i, and the interval's limit is not far below the best pointwise one.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "planner/limits/AxisJerkLimit.hpp"
#include "planner/geometry/CircularArc.hpp"
#include "planner/limits/CurveSpeedLimit.hpp"
#include "planner/limits/JunctionSpeedLimit.hpp"
#include "planner/geometry/Line.hpp"
#include "planner/geometry/ReferenceCurves.hpp"

namespace nurbsd::planner {
namespace {

using Eigen::Vector3d;

// A small-radius machine on which the axes' jerk binds: chord tolerance and axis accelerations so
// generous that only the centripetal limit sqrt(A/k), the path jerk cbrt(J/k^2) and the axes' jerk
// are left.
MotionLimits jerk_bound_machine() {
  MotionLimits l;
  l.tolerance_mm = 1.0;
  l.max_accel_mm_s2 = 1000.0;
  l.max_jerk_mm_s3 = 50000.0;
  l.axes = {AxisLimit{1e6, 1e9, 55000.0}, AxisLimit{1e6, 1e9, 60000.0}, AxisLimit{1e6, 1e9, 52000.0}};
  return l;
}

// The largest v with |t| J + 3 |kn| A v + |kn'| v^3 <= J_i, by bisection.
double pointwise_limit(double t, double kn, double knp, double A, double J, double Ji) {
  auto f = [&](double v) { return t * J + 3 * kn * A * v + knp * v * v * v - Ji; };
  if (f(1e7) <= 0) return 1e7;
  double lo = 0, hi = 1e7;
  for (int i = 0; i < 200; ++i) (f(0.5 * (lo + hi)) <= 0 ? lo : hi) = 0.5 * (lo + hi);
  return lo;
}

double axis_jerk(const Vector3d& t, const Vector3d& kn, const Vector3d& knp, int i, double v, const MotionLimits& l) {
  return std::abs(t[i]) * l.max_jerk_mm_s3 + 3 * std::abs(kn[i]) * l.max_accel_mm_s2 * v + std::abs(knp[i]) * v * v * v;
}

// Circle about c of radius r spanned by e1, e2 (counter-clockwise from e1 to e2) at angle phi.
struct CircleFrame {
  Vector3d t, kn, knp;
};
CircleFrame circle_at(const Vector3d& e1, const Vector3d& e2, double r, double phi) {
  const Vector3d t = -std::sin(phi) * e1 + std::cos(phi) * e2;
  return {t, -(std::cos(phi) * e1 + std::sin(phi) * e2) / r, -t / (r * r)};
}

TEST(AxisJerkLimit, RootOfTheCubicInEachForm) {
  const double A = 1000, J = 50000, Ji = 60000;
  for (const AxisJerkShare s : {AxisJerkShare{0.5, 0.1, 0.0}, AxisJerkShare{0.5, 0.0, 0.01}, AxisJerkShare{1.0, 0.1, 0.01},
                                AxisJerkShare{0.2, 2.0, 1e-6}, AxisJerkShare{0.9, 1e-6, 4.0}}) {
    const double v = axis_jerk_speed_limit(s, A, J, Ji);
    EXPECT_NEAR(v, pointwise_limit(s.tangent, s.curvature, s.curvature_rate, A, J, Ji), 1e-9 * v);
  }
  EXPECT_TRUE(std::isinf(axis_jerk_speed_limit({1.0, 0.0, 0.0}, A, J, Ji)));  // a line
  EXPECT_TRUE(std::isinf(axis_jerk_speed_limit({1.0, 0.1, 0.1}, A, J, INFINITY)));
  EXPECT_EQ(axis_jerk_speed_limit({1.0, 0.1, 0.1}, A, J, J), 0.0);  // nothing left for turning
}

TEST(AxisJerkLimit, ArcLengthDerivativesOfArcsInEachPlane) {
  const Vector3d c(5, -3, 2);
  const double r = 7;
  for (const Vector3d normal : {Vector3d::UnitZ(), Vector3d::UnitX(), Vector3d::UnitY()}) {
    const Vector3d e1 = normal.unitOrthogonal(), e2 = normal.cross(e1);
    const CircularArc arc(c + r * e1, c - r * e1, c, normal, ArcDirection::counter_clockwise);
    for (int k = 0; k <= 20; ++k) {
      const double u = k / 20.0;
      const ArcLengthDerivatives a = arc_length_derivatives(arc.derivatives(u, 3));
      const CircleFrame e = circle_at(e1, e2, r, M_PI * u);
      EXPECT_LT((a.tangent - e.t).norm(), 1e-12);
      EXPECT_LT((a.curvature - e.kn).norm(), 1e-12);
      EXPECT_LT((a.curvature_rate - e.knp).norm(), 1e-12);
    }
  }
}

TEST(AxisJerkLimit, ArcLengthDerivativesOfTheRationalCircle) {
  // Table III's circle: a rational quadratic whose speed in u varies, so every term of the chain rule counts.
  const Nurbs circle = yang_red_circle();
  for (int k = 0; k <= 200; ++k) {
    const double u = k / 200.0;
    const CurveDerivatives d = circle.derivatives(u, 3);
    const double phi = std::atan2(d.point.y(), d.point.x());
    const CircleFrame e = circle_at(Vector3d::UnitX(), Vector3d::UnitY(), 200, phi);
    const ArcLengthDerivatives a = arc_length_derivatives(d);
    EXPECT_LT((a.tangent - e.t).norm(), 1e-12) << u;
    EXPECT_LT((a.curvature - e.kn).norm(), 1e-12 / 200) << u;
    EXPECT_LT((a.curvature_rate - e.knp).norm(), 1e-12 / (200 * 200)) << u;
  }
}

TEST(AxisJerkLimit, ArcLengthDerivativesOfACubicMatchFiniteDifferences) {
  const Nurbs cubic = sample_cubic();
  const double h = 1e-5;
  // Inside the knot spans: the third derivative jumps at the knots, a difference across one tells nothing.
  const std::vector<double> knots = cubic.breakpoints();
  for (std::size_t span = 0; span + 1 < knots.size(); ++span) {
    for (double f : {0.2, 0.5, 0.8}) {
      const double u = knots[span] + f * (knots[span + 1] - knots[span]);
      const double sigma = cubic.derivatives(u, 1).d1.norm();
      const ArcLengthDerivatives a = arc_length_derivatives(cubic.derivatives(u, 3));
      const ArcLengthDerivatives lo = arc_length_derivatives(cubic.derivatives(u - h, 3));
      const ArcLengthDerivatives hi = arc_length_derivatives(cubic.derivatives(u + h, 3));
      // d/ds = (1 / sigma) d/du, central differences in u.
      const Vector3d kn = (hi.tangent - lo.tangent) / (2 * h * sigma);
      const Vector3d knp = (hi.curvature - lo.curvature) / (2 * h * sigma);
      EXPECT_LT((a.curvature - kn).norm(), 1e-6 * (1 + kn.norm())) << u;
      EXPECT_LT((a.curvature_rate - knp).norm(), 1e-5 * (1 + knp.norm())) << u;
    }
  }
}

TEST(AxisJerkLimit, LinesAreLimitedOnlyByWhatTheyWereBefore) {
  MotionLimits l = jerk_bound_machine();
  MotionLimits no_axis_jerk = l;
  for (AxisLimit& a : no_axis_jerk.axes) a.max_jerk = INFINITY;
  for (const Vector3d& end : {Vector3d(100, 0, 0), Vector3d(30, 40, 0), Vector3d(1, -2, 3)}) {
    const Line line(Vector3d::Zero(), end);
    const ArcLengthTable table(line);
    const auto with = curve_speed_limits(table, l), without = curve_speed_limits(table, no_axis_jerk);
    ASSERT_EQ(with.size(), without.size());
    for (std::size_t k = 0; k < with.size(); ++k) EXPECT_EQ(with[k].v_max, without[k].v_max);
  }
  // On a line along X all of the path's jerk reaches X: refused unless J < J_x.
  l.axes[0].max_jerk = l.max_jerk_mm_s3;
  EXPECT_NE(check_limits(l).find("path jerk 50000 mm/s^3 must be below axis X's 50000 mm/s^3"), std::string::npos)
      << check_limits(l);
  l.axes[0].max_jerk = 0;
  EXPECT_NE(check_limits(l).find("axis X limits must be > 0"), std::string::npos) << check_limits(l);
}

// Every interval of a circle's table against the closed form; returns the smallest ratio of the
// interval's limit to the best pointwise limit in it, and how many intervals the axis jerk set.
struct CircleCheck {
  double worst_ratio = 1e300;
  int axis_bound = 0;
};
CircleCheck check_circle(const Curve& curve, const Vector3d& e1, const Vector3d& e2, double r, double phi0,
                         const MotionLimits& l) {
  const ArcLengthTable table(curve);
  const std::vector<SpeedLimitInterval> limits = curve_speed_limits(table, l);
  CircleCheck out;
  const double k = 1 / r, A = l.max_accel_mm_s2, J = l.max_jerk_mm_s3;
  // What the other limits give on this machine: centripetal and the path's turning jerk (the chord is far).
  const double others = std::min(std::sqrt(A / k), std::cbrt(J / (k * k)));
  double s0 = 0;
  for (const SpeedLimitInterval& in : limits) {
    double best = others;
    const int n = std::max(64, static_cast<int>((in.s_end - s0) / r / 1e-3));
    for (int j = 0; j <= n; ++j) {
      const double phi = phi0 + (s0 + (in.s_end - s0) * j / n) / r;
      const CircleFrame e = circle_at(e1, e2, r, phi);
      for (int i = 0; i < 3; ++i) {
        const auto axis = static_cast<std::size_t>(i);
        EXPECT_LE(axis_jerk(e.t, e.kn, e.knp, i, in.v_max, l), l.axes[axis].max_jerk * (1 + 1e-9))
            << "axis " << i << " at phi " << phi << ", v " << in.v_max;
        best = std::min(best, pointwise_limit(std::abs(e.t[i]), std::abs(e.kn[i]), std::abs(e.knp[i]), A, J,
                                              l.axes[axis].max_jerk));
      }
    }
    EXPECT_LE(in.v_max, best * (1 + 1e-9));
    out.worst_ratio = std::min(out.worst_ratio, in.v_max / best);
    if (best < others) ++out.axis_bound;
    s0 = in.s_end;
  }
  return out;
}

TEST(AxisJerkLimit, ArcsInEachPlaneKeepEveryAxisWithinItsJerk) {
  const MotionLimits l = jerk_bound_machine();
  const double r = 10;
  for (const Vector3d normal : {Vector3d::UnitZ(), Vector3d::UnitX(), Vector3d::UnitY()}) {
    const Vector3d e1 = normal.unitOrthogonal(), e2 = normal.cross(e1);
    const CircularArc arc(r * e1, r * e1, Vector3d::Zero(), normal, ArcDirection::counter_clockwise);  // full turn
    const CircleCheck c = check_circle(arc, e1, e2, r, 0.0, l);
    std::printf("[ arc about %s ] axis jerk set %d intervals; interval limit >= %.4f of the pointwise one\n",
                normal == Vector3d::UnitZ() ? "Z" : normal == Vector3d::UnitX() ? "X" : "Y", c.axis_bound, c.worst_ratio);
    EXPECT_GT(c.axis_bound, 0);  // the test would not show anything otherwise
    EXPECT_GT(c.worst_ratio, 0.9);
  }
}

TEST(AxisJerkLimit, RationalCircleKeepsEveryAxisWithinItsJerk) {
  MotionLimits l = jerk_bound_machine();
  // Radius 200: the turning terms are small, so only axes barely above the path jerk bind.
  l.axes[0].max_jerk = l.axes[1].max_jerk = 50200;
  const CircleCheck c = check_circle(yang_red_circle(), Vector3d::UnitX(), Vector3d::UnitY(), 200, 0.0, l);
  std::printf("[ rational circle ] axis jerk set %d intervals; interval limit >= %.4f of the pointwise one\n",
              c.axis_bound, c.worst_ratio);
  EXPECT_GT(c.axis_bound, 0);
  EXPECT_GT(c.worst_ratio, 0.9);
}

// Third differences / T^3 of each axis along a chain of chords (from its start, direction angles per chord in
// the XY plane), sampled at constant speed v with every phase over two chords around its middle.
Vector3d sampled_chain_jerk(const std::vector<double>& angles, double chord, double v, double cycle) {
  std::vector<Vector3d> pts{Vector3d::Zero()};
  for (double a : angles) pts.push_back(pts.back() + chord * Vector3d(std::cos(a), std::sin(a), 0));
  auto at = [&](double s) {
    const std::size_t k = std::min(static_cast<std::size_t>(s / chord), pts.size() - 2);
    return Vector3d(pts[k] + (pts[k + 1] - pts[k]) * (s / chord - double(k)));
  };
  const double h = v * cycle, middle = chord * double(angles.size()) / 2;
  Vector3d worst = Vector3d::Zero();
  for (int q = 0; q < 400; ++q) {
    const double s = middle - 1.5 * h - chord + q * 2 * chord / 400;
    const Vector3d d3 = at(s + 3 * h) - 3 * at(s + 2 * h) + 3 * at(s + h) - at(s);
    worst = worst.cwiseMax(d3.cwiseAbs() / (cycle * cycle * cycle));
  }
  return worst;
}

TEST(AxisJerkLimit, KinksCloserThanOneDifferenceKeepTheAxisJerkBySampling) {
  // 0.01 mm chords of a circle of radius 10 in XY, and a zigzag of them (every other chord turned by 1 mrad):
  // several kinks in the three cycles of one third difference. At the junction limit, at the fastest the
  // path moves around it (v + A T), every sampling phase keeps each axis within what the path's own jerk
  // leaves of it (J_i - |t_i| J).
  const MotionLimits l = jerk_bound_machine();
  const double r = 10, step = 0.01, dphi = step / r, phi = 0.3;
  auto at = [&](double p) { return Vector3d(r * std::cos(p), r * std::sin(p), 0); };
  const Line a(at(phi - dphi), at(phi)), b(at(phi), at(phi + dphi));
  const double v = junction_speed_limit(ArcLengthTable(a), ArcLengthTable(b), l);
  ASSERT_GT(v, 0.0);
  std::vector<double> circle, zigzag;
  for (int k = 0; k < 401; ++k) {
    circle.push_back(phi + M_PI / 2 + (k - 200) * dphi);  // the junction at the middle
    zigzag.push_back(phi + M_PI / 2 + (k % 2 ? 1e-3 : 0.0));
  }
  const double v_hi = v + l.max_accel_mm_s2 * l.cycle_s;
  for (const auto* chain : {&circle, &zigzag}) {
    const Vector3d jerk = sampled_chain_jerk(*chain, step, v_hi, l.cycle_s);
    for (int i = 0; i < 2; ++i) {
      const double tangent = std::abs(i == 0 ? std::sin(phi) : std::cos(phi));
      EXPECT_LE(jerk[i], l.axes[std::size_t(i)].max_jerk - tangent * l.max_jerk_mm_s3)
          << (chain == &circle ? "circle" : "zigzag") << " axis " << i << " at " << v << " mm/s";
    }
  }
  // 0.1 mm chords of a 20 mm circle: one to three kinks per difference near 100 mm/s. Within the budget at
  // the junction limit; at the circle's own pointwise limit (what the kinks, taken as a curve, once got)
  // the sampled jerk breaks the axis limit itself.
  const double r2 = 20, step2 = 0.1, dphi2 = step2 / r2;
  auto at2 = [&](double p) { return Vector3d(r2 * std::cos(p), r2 * std::sin(p), 0); };
  const Line in2(at2(phi - dphi2), at2(phi)), out2(at2(phi), at2(phi + dphi2));
  const double v2 = junction_speed_limit(ArcLengthTable(in2), ArcLengthTable(out2), l);
  std::vector<double> coarse;
  for (int k = 0; k < 401; ++k) coarse.push_back(phi + M_PI / 2 + (k - 200) * dphi2);
  const Vector3d kept = sampled_chain_jerk(coarse, step2, v2 + l.max_accel_mm_s2 * l.cycle_s, l.cycle_s);
  EXPECT_LE(kept[0], l.axes[0].max_jerk - std::sin(phi) * l.max_jerk_mm_s3) << "at " << v2 << " mm/s";
  EXPECT_LE(kept[1], l.axes[1].max_jerk - std::cos(phi) * l.max_jerk_mm_s3) << "at " << v2 << " mm/s";
  double as_curve = 1e300;
  const CircleFrame e = circle_at(Vector3d::UnitX(), Vector3d::UnitY(), r2, phi);
  for (int i = 0; i < 2; ++i)
    as_curve = std::min(as_curve, pointwise_limit(std::abs(e.t[i]), std::abs(e.kn[i]), std::abs(e.knp[i]), l.max_accel_mm_s2,
                                                  l.max_jerk_mm_s3, l.axes[std::size_t(i)].max_jerk));
  const Vector3d broken = sampled_chain_jerk(coarse, step2, as_curve, l.cycle_s);
  std::printf("[ 0.1 mm chords, r 20 ] junction %.3f mm/s; as a curve %.3f mm/s, sampled Y jerk %.0f mm/s^3\n", v2, as_curve,
              broken[1]);
  EXPECT_GT(broken[1], l.axes[1].max_jerk);
  // Long segments: the path's one-kink jerk bound J T^2 / |dT| covers the axes.
  const Line c(Vector3d::Zero(), Vector3d(10, 0, 0)), d(Vector3d(10, 0, 0), Vector3d(20, 0.01, 0));
  const double kink = (Vector3d(10, 0.01, 0).normalized() - Vector3d::UnitX()).norm();
  EXPECT_NEAR(junction_speed_limit(ArcLengthTable(c), ArcLengthTable(d), l), 50000 * 1e-6 / kink, 1e-9);
}

}  // namespace
}  // namespace nurbsd::planner
