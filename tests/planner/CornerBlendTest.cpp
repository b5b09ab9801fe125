// Corner blends checked against geometry the blend code does not use: closed-form distances to the
// programmed lines and arcs, brute-force sampling, the symmetric midpoint formula, and finite differences.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <memory>
#include <numbers>
#include <vector>

#include "ExpectThrowWith.hpp"
#include "planner/geometry/CircularArc.hpp"
#include "planner/blending/CornerBlend.hpp"
#include "planner/geometry/CurveFrame.hpp"
#include "planner/geometry/Line.hpp"
#include "planner/geometry/Nurbs.hpp"
#include "planner/geometry/TrimmedCurve.hpp"

namespace nurbsd::planner {
namespace {

using Eigen::Vector3d;
constexpr double pi = std::numbers::pi;
double deg(double d) { return d * pi / 180.0; }
Eigen::Matrix3d rotation_z(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

double distance_to_segment(const Vector3d& p, const Vector3d& a, const Vector3d& b) {
  const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
  return (p - (a + t * (b - a))).norm();
}

// Planar arc: the nearest point is radial when the foot lies inside the sweep, else an end.
double distance_to_arc(const Vector3d& p, const CircularArc& arc) {
  const Vector3d n = arc.normal();
  const Vector3d e1 = (arc.point(0.0) - arc.centre()).normalized();
  const Vector3d e2 = n.cross(e1);
  const Vector3d q = p - arc.centre();
  const Vector3d q_plane = q - q.dot(n) * n;
  double phi = std::atan2(q_plane.dot(e2), q_plane.dot(e1));
  const double sweep = arc.sweep();
  if (sweep > 0 && phi < 0) phi += 2 * pi;
  if (sweep < 0 && phi > 0) phi -= 2 * pi;
  if (phi / sweep >= 0.0 && phi / sweep <= 1.0)
    return std::hypot(q_plane.norm() - arc.radius(), q.dot(n));
  return std::min((p - arc.point(0.0)).norm(), (p - arc.point(1.0)).norm());
}

using DistanceTo = std::function<double(const Vector3d&)>;

DistanceTo distance_to(const Curve& c) {
  if (const auto* line = dynamic_cast<const Line*>(&c))
    return [line](const Vector3d& p) { return distance_to_segment(p, line->start(), line->end()); };
  if (const auto* arc = dynamic_cast<const CircularArc*>(&c))
    return [arc](const Vector3d& p) { return distance_to_arc(p, *arc); };
  // Anything else: a fine polyline of the curve (chords of 1/5000 of the parameter range, sag below 1e-5 mm).
  std::vector<Vector3d> pts;
  for (int i = 0; i <= 5000; ++i) pts.push_back(c.point(c.u_begin() + (c.u_end() - c.u_begin()) * i / 5000.0));
  return [pts](const Vector3d& p) {
    double d = INFINITY;
    for (std::size_t i = 1; i < pts.size(); ++i) d = std::min(d, distance_to_segment(p, pts[i - 1], pts[i]));
    return d;
  };
}

struct Independent {
  double from_path = 0.0;    // farthest blend point from the programmed path (both whole curves)
  double corner_miss = 0.0;  // distance from the programmed corner point to the blend
};

Independent measure(const CornerBlendResult& r, const Curve& first, const Curve& second) {
  const DistanceTo d1 = distance_to(first);
  const DistanceTo d2 = distance_to(second);
  const Vector3d corner = first.point(first.u_end());
  Independent m{0.0, INFINITY};
  for (int i = 0; i <= 4000; ++i) {
    const Vector3d p = r.blend->point(i / 4000.0);
    m.from_path = std::max(m.from_path, std::min(d1(p), d2(p)));
    m.corner_miss = std::min(m.corner_miss, (p - corner).norm());
  }
  return m;
}

struct Corner {
  std::unique_ptr<Curve> first;
  std::unique_ptr<Curve> second;
};

// Two lines of the given lengths meeting at c, turning by theta in the plane of (x, y).
Corner line_line(const Vector3d& c, const Vector3d& x, const Vector3d& y, double theta, double l1, double l2) {
  const Vector3d out = std::cos(theta) * x + std::sin(theta) * y;
  return {std::make_unique<Line>(c - l1 * x, c), std::make_unique<Line>(c, c + l2 * out)};
}

CornerBlendResult blend(const Corner& corner, double P, double fraction = 0.5) {
  const ArcLengthTable a(*corner.first);
  const ArcLengthTable b(*corner.second);
  CornerBlend::Options o;
  o.tolerance = P;
  o.max_trim_fraction = fraction;
  return CornerBlend(o).calculate(a, b);
}

TEST(CornerBlend, LineLineStaysWithinToleranceAndUsesIt) {
  const Vector3d x = Vector3d(1, 2, -0.5).normalized();
  const Vector3d y = x.cross(Vector3d(0.3, -1, 2)).normalized();
  int long_cases = 0;
  for (double P : {0.05, 0.01, 0.002}) {
    for (double angle : {1e-4, 0.5, 3.0, 15.0, 30.0, 45.0, 60.0, 90.0, 120.0, 135.0, 150.0, 165.0, 174.0}) {
      for (double len : {50.0, 1.0, 0.1, 0.01}) {
        const Corner c = line_line({3, -1, 7}, x, y, deg(angle), len, 0.7 * len);
        const CornerBlendResult r = blend(c, P);
        ASSERT_EQ(r.kind, CornerKind::blended) << angle;
        EXPECT_NEAR(r.angle, deg(angle), 1e-9);
        const Independent m = measure(r, *c.first, *c.second);
        SCOPED_TRACE(testing::Message() << "P " << P << " angle " << angle << " len " << len);
        EXPECT_LE(r.deviation, P);
        EXPECT_LE(m.from_path, P * (1 + 1e-9));
        EXPECT_LE(m.corner_miss, P * (1 + 1e-9));
        EXPECT_NEAR(m.corner_miss, r.deviation, 1e-9 * P + 1e-12) << "the corner is what the blend misses most";
        EXPECT_LE(r.trim_a, 0.5 * 0.7 * len * (1 + 1e-12));
        EXPECT_LE(r.trim_b, 0.5 * 0.7 * len * (1 + 1e-12));
        if (r.trim_a < 0.5 * 0.7 * len * (1 - 1e-9)) {  // tolerance-bound, not length-bound
          ++long_cases;
          EXPECT_GE(m.corner_miss, 0.999 * P) << "the blend must use the tolerance";
        }
      }
    }
  }
  EXPECT_GT(long_cases, 30) << "most cases must be tolerance-bound";
}

TEST(CornerBlend, SymmetricLineLineMatchesTheMidpointFormula) {
  // Control points on the legs at L, q1 L, q2 L from the corner: by the Bernstein weights at 1/2
  // (1, 5, 10, 10, 5, 1)/32, B(1/2) = C + (1 + 5 q1 + 10 q2)/32 L (T1 - T0), so the midpoint misses the
  // corner by (1 + 5 q1 + 10 q2)/16 L sin(theta/2), and that must be P.
  const Vector3d C(1, 2, 3);
  const Vector3d x = Vector3d::UnitX();
  const Vector3d y = Vector3d::UnitY();
  for (double angle : {10.0, 45.0, 90.0, 100.0, 135.0, 160.0}) {
    const double theta = deg(angle);
    const double P = 0.05;
    const Corner c = line_line(C, x, y, theta, 100.0, 100.0);
    const CornerBlendResult r = blend(c, P);
    const CornerBlend::LegSpacing q = CornerBlend::leg_spacing(theta);
    const double w = (1.0 + 5.0 * q.q1 + 10.0 * q.q2) / 32.0;
    const double L = P / (2.0 * w * std::sin(theta / 2));
    EXPECT_NEAR(r.trim_a, L, 1e-8 * L);
    EXPECT_NEAR(r.trim_b, L, 1e-8 * L);
    const Vector3d t1 = std::cos(theta) * x + std::sin(theta) * y;
    const double l = r.trim_a;  // the construction's own L, a hair (1e-9) inside the tolerance
    const std::array<Vector3d, 6> legs{C - l * x, C - q.q1 * l * x, C - q.q2 * l * x,
                                       C + q.q2 * l * t1, C + q.q1 * l * t1, C + l * t1};
    for (int i = 0; i < 6; ++i)
      EXPECT_LT((r.blend->points()[i] - legs[i]).norm(), 1e-12 * (1 + C.norm())) << "control point " << i << " at " << angle;
    EXPECT_LT((r.blend->point(0.5) - (C + w * l * (t1 - x))).norm(), 1e-12);
    const double formula = 2.0 * w * r.trim_a * std::sin(theta / 2);
    EXPECT_NEAR(r.deviation, formula, 1e-10) << "sampled maximum vs. closed form at " << angle;
    EXPECT_NEAR(formula, P, 1e-8 * P);
  }
}

TEST(CornerBlend, LegSpacingFollowsTheOptimisedTable) {
  // The nodes every 15 deg, and straight lines between them.
  EXPECT_DOUBLE_EQ(CornerBlend::leg_spacing(deg(90)).q1, 0.82);
  EXPECT_DOUBLE_EQ(CornerBlend::leg_spacing(deg(90)).q2, 0.39);
  EXPECT_NEAR(CornerBlend::leg_spacing(deg(127.5)).q1, 0.5 * (0.85 + 0.91), 1e-12);
  EXPECT_NEAR(CornerBlend::leg_spacing(deg(127.5)).q2, 0.5 * (0.50 + 0.59), 1e-12);
  EXPECT_DOUBLE_EQ(CornerBlend::leg_spacing(0.0).q2, 0.27);
  EXPECT_DOUBLE_EQ(CornerBlend::leg_spacing(pi).q2, 0.91);
  for (double a = 0.0; a <= 180.0; a += 0.5) {
    const CornerBlend::LegSpacing q = CornerBlend::leg_spacing(deg(a));
    EXPECT_LT(q.q2, q.q1) << "Q2 must lie nearer the corner than Q1 at " << a;
    EXPECT_LT(q.q1, 1.0);
  }
}

// Unit tangent and curvature vector at u from the curve's own points (one-sided when `side` is -1 or +1),
// independent of its analytic derivatives.
struct FiniteFrame {
  Vector3d tangent;
  Vector3d curvature;  // k N
};

FiniteFrame finite_frame(const Curve& c, double u, int side, double h) {
  const auto p = [&](double k) { return c.point(u + side * k * h); };
  // Second-order one-sided differences in the direction `side`.
  const Vector3d d1 = side * (-3.0 * p(0) + 4.0 * p(1) - p(2)) / (2 * h);
  const Vector3d d2 = (2.0 * p(0) - 5.0 * p(1) + 4.0 * p(2) - p(3)) / (h * h);
  const double s2 = d1.squaredNorm();
  return {d1.normalized(), d1.cross(d2).cross(d1) / (s2 * s2)};
}

void expect_g2_joins(const CornerBlendResult& r, const Curve& first, const Curve& second) {
  ASSERT_TRUE(r.blend);
  const double h_blend = 1e-4;
  const double h1 = 1e-4 * (first.u_end() - first.u_begin());
  const double h2 = 1e-4 * (second.u_end() - second.u_begin());
  const FiniteFrame in = finite_frame(first, r.u_a, -1, h1);
  const FiniteFrame b0 = finite_frame(*r.blend, 0.0, +1, h_blend);
  const FiniteFrame b1 = finite_frame(*r.blend, 1.0, -1, h_blend);
  const FiniteFrame out = finite_frame(second, r.u_b, +1, h2);
  EXPECT_LT((in.tangent - b0.tangent).norm(), 1e-6) << "G1 where the blend starts";
  EXPECT_LT((b1.tangent - out.tangent).norm(), 1e-6) << "G1 where the blend ends";
  const double k_scale = std::max(1.0, r.max_curvature);
  EXPECT_LT((in.curvature - b0.curvature).norm(), 1e-4 * k_scale) << "G2 where the blend starts";
  EXPECT_LT((b1.curvature - out.curvature).norm(), 1e-4 * k_scale) << "G2 where the blend ends";
  EXPECT_LT((r.blend->point(0.0) - first.point(r.u_a)).norm(), 1e-12);
  EXPECT_LT((r.blend->point(1.0) - second.point(r.u_b)).norm(), 1e-12);
}

TEST(CornerBlend, LineLineJoinsAreTangentAndCurvatureContinuous) {
  const Corner c = line_line({0, 0, 0}, Vector3d::UnitX(), Vector3d::UnitY(), deg(70), 10, 10);
  const CornerBlendResult r = blend(c, 0.05);
  expect_g2_joins(r, *c.first, *c.second);
}

TEST(CornerBlend, LineIntoArcAndArcIntoArc) {
  const Vector3d z = Vector3d::UnitZ();
  // Line along +x into a ccw arc of radius 5 that leaves (10, 0) at 60 deg to the line.
  const Vector3d corner(10, 0, 0);
  const Vector3d centre = corner + 5.0 * Vector3d(-std::sin(deg(60)), std::cos(deg(60)), 0);
  const Vector3d arc_end = centre + (rotation_z(deg(100)) * (corner - centre));
  const Line line({0, 0, 0}, corner);
  const CircularArc arc(corner, arc_end, centre, z, ArcDirection::counter_clockwise);
  // Arc into arc: a cw arc of radius 3 from arc_end, turning 50 deg from the first arc's end tangent.
  const CurveDerivatives e = arc.derivatives(1.0, 1);
  const Vector3d t_end = e.d1.normalized();
  const Vector3d t_next = rotation_z(deg(-50)) * t_end;
  const Vector3d centre2 = arc_end + 3.0 * Vector3d(t_next.y(), -t_next.x(), 0);  // right of t_next: cw
  const CircularArc arc2(arc_end, centre2 + rotation_z(deg(-80)) * (arc_end - centre2), centre2, z,
                         ArcDirection::clockwise);
  // Arc into a line, turning the other way.
  const Vector3d t2 = arc2.derivatives(1.0, 1).d1.normalized();
  const Line out(arc2.point(1.0), arc2.point(1.0) + 8.0 * (rotation_z(deg(75)) * t2));

  struct Case { const Curve* a; const Curve* b; double angle; };
  for (const Case& k : {Case{&line, &arc, 60.0}, Case{&arc, &arc2, 50.0}, Case{&arc2, &out, 75.0}}) {
    for (double P : {0.05, 0.01}) {
      SCOPED_TRACE(testing::Message() << "corner of " << k.angle << " deg, P " << P);
      const ArcLengthTable ta(*k.a);
      const ArcLengthTable tb(*k.b);
      CornerBlend::Options o;
      o.tolerance = P;
      const CornerBlendResult r = CornerBlend(o).calculate(ta, tb);
      ASSERT_EQ(r.kind, CornerKind::blended);
      EXPECT_NEAR(r.angle, deg(k.angle), 1e-9);
      EXPECT_LE(r.deviation, P);
      EXPECT_GE(r.deviation, 0.99 * P) << "long neighbours: the tolerance is used";
      const Independent m = measure(r, *k.a, *k.b);
      EXPECT_LE(m.from_path, P * (1 + 1e-6));
      EXPECT_LE(m.corner_miss, P * (1 + 1e-6));
      EXPECT_GE(m.corner_miss, 0.98 * P);
      expect_g2_joins(r, *k.a, *k.b);
      // The blend is no sharper than it has to be: a circle through the corner's neighbourhood within P.
      EXPECT_GT(r.max_curvature, 0.0);
      EXPECT_LT(r.max_curvature, 10.0 / P);
    }
  }
}

TEST(CornerBlend, NurbsEndIntoLine) {
  const Nurbs curve(3, {{0, 0, 0}, {2, 3, 0}, {5, 3, 1}, {8, 0, 1}, {10, 1, 2}}, {1, 2, 0.7, 1, 1},
                    {0, 0, 0, 0, 0.4, 1, 1, 1, 1});
  const Vector3d end = curve.point(1.0);
  const Vector3d t = curve.derivatives(1.0, 1).d1.normalized();
  const Vector3d side = t.cross(Vector3d(0, 0, 1)).normalized();
  const Line line(end, end + 6.0 * (std::cos(deg(80)) * t + std::sin(deg(80)) * side));
  const ArcLengthTable ta(curve);
  const ArcLengthTable tb(line);
  const CornerBlendResult r = CornerBlend({.tolerance = 0.02}).calculate(ta, tb);
  ASSERT_EQ(r.kind, CornerKind::blended);
  EXPECT_NEAR(r.angle, deg(80), 1e-9);
  EXPECT_LE(r.deviation, 0.02);
  EXPECT_GE(r.deviation, 0.99 * 0.02);
  const Independent m = measure(r, curve, line);
  EXPECT_LE(m.from_path, 0.02 * (1 + 1e-6));
  EXPECT_LE(m.corner_miss, 0.02 * (1 + 1e-6));
  expect_g2_joins(r, curve, line);
}

TEST(CornerBlend, ShortCamSegmentsNeverOverlap) {
  // A 0.01 mm polyline zigzagging by 90 deg and one approximating a circle of radius 2 mm; P is five times
  // the segment length, so every trim is bound by half a neighbour.
  for (double turn : {90.0, 0.2864789}) {  // 0.01 mm chords on r = 2 turn by 0.2865 deg
    std::vector<Vector3d> pts{{0, 0, 0}};
    double heading = 0.0;
    for (int i = 0; i < 200; ++i) {
      pts.push_back(pts.back() + 0.01 * Vector3d(std::cos(heading), std::sin(heading), 0));
      heading += (turn > 1.0 && i % 2 == 1 ? -1 : 1) * deg(turn);
    }
    std::vector<std::unique_ptr<Line>> lines;
    std::vector<std::unique_ptr<ArcLengthTable>> tables;
    for (std::size_t i = 1; i < pts.size(); ++i) {
      lines.push_back(std::make_unique<Line>(pts[i - 1], pts[i]));
      tables.push_back(std::make_unique<ArcLengthTable>(*lines.back()));
    }
    const CornerBlend blender({.tolerance = 0.05});
    std::vector<CornerBlendResult> corners;
    for (std::size_t i = 1; i < lines.size(); ++i) corners.push_back(blender.calculate(*tables[i - 1], *tables[i]));
    for (std::size_t i = 0; i < corners.size(); ++i) {
      ASSERT_EQ(corners[i].kind, CornerKind::blended);
      EXPECT_LE(corners[i].deviation, 0.05);
      const Independent m = measure(corners[i], *lines[i], *lines[i + 1]);
      EXPECT_LE(m.from_path, 0.05);
      if (i > 0) {
        // Line i is cut at its start by corner i-1 and at its end by corner i: the cuts must not cross.
        EXPECT_LE(corners[i - 1].u_b, corners[i].u_a + 1e-12) << "blends overlap on segment " << i;
        EXPECT_LE(corners[i - 1].trim_b + corners[i].trim_a, 0.01 * (1 + 1e-12));
      }
    }
  }
}

TEST(CornerBlend, SquareWithP005StaysWithinTheSquare) {
  const double P = 0.05;
  const std::vector<Vector3d> v{{0, 0, 0}, {20, 0, 0}, {20, 20, 0}, {0, 20, 0}};
  std::vector<std::unique_ptr<Line>> sides;
  std::vector<std::unique_ptr<ArcLengthTable>> tables;
  for (int i = 0; i < 4; ++i) {
    sides.push_back(std::make_unique<Line>(v[i], v[(i + 1) % 4]));
    tables.push_back(std::make_unique<ArcLengthTable>(*sides.back()));
  }
  const CornerBlend blender({.tolerance = P});
  const auto to_square = [&](const Vector3d& p) {
    double d = INFINITY;
    for (int i = 0; i < 4; ++i) d = std::min(d, distance_to_segment(p, v[i], v[(i + 1) % 4]));
    return d;
  };
  double worst = 0.0;
  for (int i = 0; i < 4; ++i) {
    const CornerBlendResult r = blender.calculate(*tables[i], *tables[(i + 1) % 4]);
    ASSERT_EQ(r.kind, CornerKind::blended);
    double corner_miss = INFINITY;
    for (int k = 0; k <= 4000; ++k) {
      const Vector3d p = r.blend->point(k / 4000.0);
      worst = std::max(worst, to_square(p));
      corner_miss = std::min(corner_miss, (p - v[(i + 1) % 4]).norm());
    }
    EXPECT_LE(corner_miss, P);
    EXPECT_GE(corner_miss, 0.999 * P);
    // Peak curvature of the right-angle blend times its deviation, from an independent dense evaluation of
    // the same control polygon (numpy, 1601 points): 0.41652; a circular arc within P would have 0.41421.
    EXPECT_NEAR(r.max_curvature * P, 0.41652, 0.002);
  }
  EXPECT_LE(worst, P);
  EXPECT_GT(worst, 0.6 * P) << "a blend that hugs the square this closely ignores the tolerance";
}

TEST(CornerBlend, SplicedSquareIsOneCurvatureContinuousPath) {
  // How the planner splices: side i runs from the previous corner's u_b to this corner's u_a, then the blend.
  const double P = 0.05;
  const std::vector<Vector3d> v{{0, 0, 0}, {20, 0, 0}, {20, 20, 0}, {0, 20, 0}};
  std::vector<std::shared_ptr<const Line>> sides;
  std::vector<std::unique_ptr<ArcLengthTable>> tables;
  for (int i = 0; i < 4; ++i) {
    sides.push_back(std::make_shared<Line>(v[i], v[(i + 1) % 4]));
    tables.push_back(std::make_unique<ArcLengthTable>(*sides.back()));
  }
  const CornerBlend blender({.tolerance = P});
  std::vector<CornerBlendResult> corners;
  for (int i = 0; i < 4; ++i) corners.push_back(blender.calculate(*tables[i], *tables[(i + 1) % 4]));
  std::vector<std::unique_ptr<Curve>> path;
  for (int i = 0; i < 4; ++i) {
    path.push_back(std::make_unique<TrimmedCurve>(sides[i], corners[(i + 3) % 4].u_b, corners[i].u_a));
    path.push_back(std::make_unique<Nurbs>(*corners[i].blend));
  }
  double length = 0.0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Curve& a = *path[i];
    const Curve& b = *path[(i + 1) % path.size()];
    const CurveFrame fa = CurveFrame::at(a.derivatives(a.u_end(), 2));
    const CurveFrame fb = CurveFrame::at(b.derivatives(b.u_begin(), 2));
    EXPECT_LT((a.point(a.u_end()) - b.point(b.u_begin())).norm(), 1e-12) << "gap after piece " << i;
    EXPECT_LT((fa.tangent - fb.tangent).norm(), 1e-12) << "kink after piece " << i;
    EXPECT_LT(std::abs(fa.curvature - fb.curvature), 1e-9) << "curvature jump after piece " << i;
    length += ArcLengthTable(a).length();
  }
  const double L = corners[0].trim_a;
  EXPECT_LT(length, 80.0);
  EXPECT_GT(length, 80.0 - 8.0 * L);
}

TEST(CornerBlend, TangentJoinsAndReversals) {
  const Line line({0, 0, 0}, {10, 0, 0});
  const CircularArc tangent_arc({10, 0, 0}, {15, 5, 0}, {10, 5, 0}, Vector3d::UnitZ(), ArcDirection::counter_clockwise);
  const Line back({10, 0, 0}, {2, 0, 0});
  const Line almost_back({10, 0, 0}, {2, 8 * std::tan(deg(2)), 0});
  const Line sharp({10, 0, 0}, {2, 8 * std::tan(deg(10)), 0});
  const ArcLengthTable tl(line), ta(tangent_arc), tb(back), tab(almost_back), ts(sharp);
  const CornerBlend blender({.tolerance = 0.05});

  const CornerBlendResult tangent = blender.calculate(tl, ta);
  EXPECT_EQ(tangent.kind, CornerKind::tangent);
  EXPECT_EQ(tangent.u_a, 1.0);
  EXPECT_EQ(tangent.u_b, 0.0);
  EXPECT_FALSE(tangent.blend);

  EXPECT_EQ(blender.calculate(tl, tb).kind, CornerKind::stop) << "a full reversal";
  EXPECT_EQ(blender.calculate(tl, tab).kind, CornerKind::stop) << "178 deg";
  const CornerBlendResult r = blender.calculate(tl, ts);
  EXPECT_EQ(r.kind, CornerKind::blended) << "170 deg";
  EXPECT_LE(r.deviation, 0.05);
  EXPECT_LE(measure(r, line, sharp).from_path, 0.05);
}

TEST(CornerBlend, RejectsBadInput) {
  EXPECT_THROW_WITH((void)CornerBlend({.tolerance = 0.0}), std::invalid_argument, "tolerance");
  EXPECT_THROW_WITH(((void)CornerBlend({.tolerance = 0.05, .max_trim_fraction = 0.6})), std::invalid_argument,
                    "never overlap");
  const Line a({0, 0, 0}, {10, 0, 0});
  const Line b({10, 0.1, 0}, {10, 10, 0});
  const ArcLengthTable ta(a), tb(b);
  EXPECT_THROW_WITH((void)CornerBlend({.tolerance = 0.05}).calculate(ta, tb), std::invalid_argument, "do not meet");
}

}  // namespace
}  // namespace nurbsd::planner
