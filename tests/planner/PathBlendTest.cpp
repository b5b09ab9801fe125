// G64 P corner blends spliced into the path, measured from the setpoints of the whole trajectory
// against the programmed polyline (every setpoint within P of it, each corner within P of the
// setpoints, and at least 0.9 P from them where P binds), the segments' own geometry at each splice
// (point, tangent and curvature vector agree: no acceleration jump) and the orientation of moves
// that carry one (the original's at the original path fraction, continuous through the blend).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <deque>
#include <limits>
#include <random>

#include "planner/geometry/Line.hpp"
#include "planner/orientation/RotationalInterpolation.hpp"
#include "GantryTrajectory.hpp"
#include "planner/trajectory/Trajectory.hpp"

namespace nurbsd::planner {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

MotionLimits gantry() { return test::gantry_limits(); }

// The corners of a polyline as G1 moves, each with G64 P tol.
class PolylineSource : public PathSource {
 public:
  PolylineSource(const std::vector<Vector3d>& corners, double tol, double feed, bool exact_stop = false) {
    for (std::size_t i = 0; i + 1 < corners.size(); ++i) {
      PathItem item;
      auto line = std::make_unique<const Line>(corners[i], corners[i + 1]);
      item.table = std::make_unique<const ArcLengthTable>(*line);
      item.curve = std::move(line);
      item.feed_mm_s = feed;
      item.blend_tolerance_mm = tol;
      item.exact_stop = exact_stop;
      item.line = static_cast<int>(i) + 1;
      items.push_back(std::move(item));
    }
  }
  std::optional<PathItem> next() override {
    if (items.empty()) return std::nullopt;
    PathItem i = std::move(items.front());
    items.pop_front();
    return i;
  }
  std::deque<PathItem> items;
};

double distance_to_segment(const Vector3d& x, const Vector3d& a, const Vector3d& b) {
  const Vector3d ab = b - a;
  const double f = std::clamp((x - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + f * ab - x).norm();
}

double distance_to_polyline(const Vector3d& x, const std::vector<Vector3d>& p) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < p.size(); ++i) d = std::min(d, distance_to_segment(x, p[i], p[i + 1]));
  return d;
}

std::vector<PathSetpoint> run(PathSource& source) { return test::run_trajectory(source); }

// What the setpoints show of the corners of `corners` blended with P.
struct Deviation {
  double off_polyline = 0.0;  // largest distance of a setpoint from the programmed polyline
  std::vector<double> corner;  // per inner corner: its distance from the polyline through the setpoints
};

Deviation measure(const std::vector<PathSetpoint>& sp, const std::vector<Vector3d>& corners) {
  Deviation d;
  std::vector<Vector3d> path{corners.front()};
  for (const PathSetpoint& p : sp) {
    path.push_back(p.machine);
    d.off_polyline = std::max(d.off_polyline, distance_to_polyline(p.machine, corners));
  }
  for (std::size_t i = 1; i + 1 < corners.size(); ++i) d.corner.push_back(distance_to_polyline(corners[i], path));
  return d;
}

void expect_blended_within(const std::vector<PathSetpoint>& sp, const std::vector<Vector3d>& corners, double P) {
  const Deviation d = measure(sp, corners);
  EXPECT_LE(d.off_polyline, P * (1 + 1e-9));
  // The setpoints' chords lie inside the blend by at most the chord tolerance.
  for (std::size_t i = 0; i < d.corner.size(); ++i) {
    EXPECT_LE(d.corner[i], P + gantry().tolerance_mm) << "corner " << i + 1;
    EXPECT_GE(d.corner[i], 0.9 * P) << "corner " << i + 1;
  }
  EXPECT_LT((sp.back().machine - corners.back()).norm(), 1e-9);
}

TEST(PathBlend, SquareCornersStayWithinP) {
  const std::vector<Vector3d> square{{0, 0, 0}, {100, 0, 0}, {100, 100, 0}, {0, 100, 0}, {0, 0, 0}};
  for (double P : {0.01, 0.05, 0.5}) {
    PolylineSource source(square, P, 100);
    const std::vector<PathSetpoint> sp = run(source);
    expect_blended_within(sp, square, P);
    // Each corner is passed moving, not stopped at; the jerk of turning bounds the speed in the
    // blend (v^3 k^2 <= J), so small blends are passed slowly.
    for (std::size_t i = 1; P >= 0.05 && i + 1 < square.size(); ++i) {
      double slowest = 1e9;
      for (const PathSetpoint& p : sp)
        if ((p.machine - square[i]).norm() < 2 * P) slowest = std::min(slowest, p.path.v);
      EXPECT_GT(slowest, 5.0) << "P " << P << " corner " << i;
    }
  }
}

// Largest third difference of the setpoints per axis, over the cycle: the axes' jerk.
double peak_axis_jerk(const std::vector<PathSetpoint>& sp, double h) {
  double peak = 0.0;
  for (std::size_t i = 3; i < sp.size(); ++i) {
    const Vector3d j = (sp[i].machine - 3 * sp[i - 1].machine + 3 * sp[i - 2].machine - sp[i - 3].machine) / (h * h * h);
    peak = std::max(peak, j.cwiseAbs().maxCoeff());
  }
  return peak;
}

TEST(PathBlend, BlendedSquareTimeAndAxisJerkAgainstExactStopAndUnblended) {
  const std::vector<Vector3d> square{{0, 0, 0}, {100, 0, 0}, {100, 100, 0}, {0, 100, 0}, {0, 0, 0}};
  const double T = gantry().cycle_s;
  PolylineSource unblended(square, 0.0, 100), exact(square, 0.0, 100, true);
  const std::vector<PathSetpoint> plain = run(unblended), stopped = run(exact);
  std::printf("square 100 mm at F6000: G61 %.4f s (axis jerk %.0f mm/s^3), G64 unblended %.4f s (%.0f)\n",
              stopped.back().t, peak_axis_jerk(stopped, T), plain.back().t, peak_axis_jerk(plain, T));
  std::vector<double> t;
  for (double P : {0.05, 0.2, 0.5, 1.0}) {
    PolylineSource blended(square, P, 100);
    const std::vector<PathSetpoint> sp = run(blended);
    t.push_back(sp.back().t);
    std::printf("  G64 P%.2f %.4f s (axis jerk %.0f mm/s^3)\n", P, sp.back().t, peak_axis_jerk(sp, T));
  }
  // A small blend is held to the speed of turning within the path jerk (v^3 k^2 <= J: 7 mm/s for
  // P0.05 here) over its whole length, and is about as slow as a stop; larger ones pay off.
  EXPECT_NEAR(t[0], stopped.back().t, 0.01 * stopped.back().t);
  for (std::size_t i = 1; i < t.size(); ++i) EXPECT_LT(t[i], t[i - 1]);
  EXPECT_LT(t[2], stopped.back().t - 0.1);
}

// A random polygon in space: legs of 5 to 40 mm, turning by 20 to 170 deg at every corner, so that
// P <= 0.2 mm binds everywhere (the blend needs less than half of the shorter leg).
std::vector<Vector3d> random_polygon(std::mt19937& rng, int legs) {
  std::uniform_real_distribution<double> length(5.0, 40.0), turn(20.0 * M_PI / 180, 170.0 * M_PI / 180),
      unit(-1.0, 1.0);
  std::vector<Vector3d> p{Vector3d::Zero()};
  Vector3d dir = Vector3d(unit(rng), unit(rng), 0.3 * unit(rng)).normalized();
  for (int i = 0; i < legs; ++i) {
    p.push_back(p.back() + length(rng) * dir);
    Vector3d n = Vector3d(unit(rng), unit(rng), 0.3 * unit(rng));
    n = (n - n.dot(dir) * dir).normalized();
    const double theta = turn(rng);
    dir = std::cos(theta) * dir + std::sin(theta) * n;
  }
  return p;
}

TEST(PathBlend, RandomPolygonsStayWithinPAndWithinTheLimits) {
  std::mt19937 rng(20261212);
  std::uniform_real_distribution<double> tol(0.01, 0.2);
  const MotionLimits l = gantry();
  for (int k = 0; k < 6; ++k) {
    const std::vector<Vector3d> polygon = random_polygon(rng, 8);
    const double P = tol(rng);
    PolylineSource source(polygon, P, 150);
    const std::vector<PathSetpoint> sp = run(source);
    SCOPED_TRACE(::testing::Message() << "polygon " << k << ", P " << P);
    expect_blended_within(sp, polygon, P);
    // Per-axis speed and acceleration from the setpoints' differences, through the blends.
    std::vector<Vector3d> p{polygon.front()};
    for (const PathSetpoint& s : sp) p.push_back(s.machine);
    Vector3d v_peak = Vector3d::Zero(), a_peak = Vector3d::Zero();
    for (std::size_t i = 1; i + 1 < p.size(); ++i) {
      v_peak = v_peak.cwiseMax(((p[i] - p[i - 1]) / l.cycle_s).cwiseAbs());
      a_peak = a_peak.cwiseMax(((p[i + 1] - 2 * p[i] + p[i - 1]) / (l.cycle_s * l.cycle_s)).cwiseAbs());
    }
    for (int i = 0; i < 3; ++i) {
      EXPECT_LE(v_peak[i], l.axes[static_cast<std::size_t>(i)].max_velocity * (1 + 1e-6)) << "axis " << i;
      EXPECT_LE(a_peak[i], l.axes[static_cast<std::size_t>(i)].max_accel * (1 + 1e-3)) << "axis " << i;
    }
  }
}

// Point, unit tangent and curvature vector k N at u.
struct Frame {
  Vector3d point, tangent, curvature;
};
Frame frame_at(const Curve& c, double u) {
  const CurveDerivatives d = c.derivatives(u, 2);
  const double s2 = d.d1.squaredNorm();
  return {d.point, d.d1.normalized(), d.d1.cross(d.d2).cross(d.d1) / (s2 * s2)};
}

TEST(PathBlend, SplicesAreG2AndPiecesAreDroppedOnlyBetweenBlends) {
  std::mt19937 rng(7);
  // Short legs and a large P: the blends take half of every leg and meet in its middle.
  for (double P : {0.05, 2.0}) {
    const std::vector<Vector3d> polygon = random_polygon(rng, 6);
    PolylineSource source(polygon, P, 100);
    PathPlannerOptions o;
    o.limits = gantry();
    PathPlanner planner(source, o);
    planner.plan_until(std::numeric_limits<double>::infinity());
    ASSERT_TRUE(planner.finished());
    const auto& segs = planner.segments();
    EXPECT_EQ(planner.stats().blends, polygon.size() - 2);
    // First and last pieces, the blends, and between them the pieces that were not used up.
    EXPECT_GE(segs.size(), planner.stats().blends + 2);
    EXPECT_LE(segs.size(), 2 * polygon.size() - 3);
    if (P < 0.1) {
      EXPECT_EQ(segs.size(), 2 * polygon.size() - 3);
    }
    for (std::size_t i = 0; i + 1 < segs.size(); ++i) {
      const Frame a = frame_at(*segs[i].curve, segs[i].curve->u_end());
      const Frame b = frame_at(*segs[i + 1].curve, segs[i + 1].curve->u_begin());
      SCOPED_TRACE(::testing::Message() << "P " << P << ", splice " << i);
      EXPECT_LT((a.point - b.point).norm(), 1e-6);
      EXPECT_LT((a.tangent - b.tangent).norm(), 1e-7);
      EXPECT_LT((a.curvature - b.curvature).norm(), 1e-6 * (1 + a.curvature.norm()));
      EXPECT_NEAR(segs[i].s_end(), segs[i + 1].s_begin, 1e-12);
    }
  }
}

TEST(PathBlend, OrientationFollowsTheOriginalFractionAndTurnsThroughTheBlend) {
  // Two FULL_POSE lines: on each, the orientation at a point is the original's at that point's
  // fraction of the whole line; through the blend it turns from one to the other without a jump.
  const Quaterniond q0(Eigen::AngleAxisd(0.3, Vector3d::UnitX()));
  const Quaterniond q1 = Quaterniond(Eigen::AngleAxisd(0.8, Vector3d(1, 2, 3).normalized())) * q0;
  const Quaterniond q2 = Quaterniond(Eigen::AngleAxisd(-0.5, Vector3d::UnitZ())) * q1;
  const std::vector<Vector3d> corners{{0, 0, 0}, {40, 0, 0}, {40, 30, 0}};
  const double P = 0.2;
  PolylineSource source(corners, P, 100);
  const Quaterniond ends[] = {q0, q1, q2};
  for (std::size_t i = 0; i < 2; ++i) {
    RotationalInterpolationInput in;
    in.mode = OrientationMode::full_pose;
    in.start = ends[i];
    in.target = ends[i + 1];
    in.path_length_mm = (corners[i + 1] - corners[i]).norm();
    source.items[i].orientation = make_rotational_interpolation(in, *source.items[i].curve);
  }
  const std::vector<PathSetpoint> sp = run(source);
  const auto expected_on_line = [&](std::size_t i, const Vector3d& x) -> std::optional<Quaterniond> {
    const Vector3d a = corners[i], b = corners[i + 1];
    if (distance_to_segment(x, a, b) > 1e-9) return std::nullopt;
    return ends[i].slerp((x - a).norm() / (b - a).norm(), ends[i + 1]);
  };
  int on_lines = 0, in_blend = 0;
  double largest_step = 0.0;
  for (std::size_t k = 0; k < sp.size(); ++k) {
    ASSERT_TRUE(sp[k].orientation.has_value());
    const Quaterniond& q = *sp[k].orientation;
    // Segments in path order: the first line's piece, the blend, the second line's piece.
    if (sp[k].segment != 1) {
      const std::optional<Quaterniond> want = expected_on_line(sp[k].segment / 2, sp[k].machine);
      ASSERT_TRUE(want) << "segment " << sp[k].segment << " at " << sp[k].machine.transpose();
      ++on_lines;
      EXPECT_LT(q.angularDistance(*want), 1e-9) << "at " << sp[k].machine.transpose();
    } else {
      ++in_blend;
      EXPECT_EQ(sp[k].line, 1);  // the block whose G64 P rounds the corner
    }
    if (k > 0) {
      // No more turn per cycle than the angular speed allows, bends included.
      const double step = q.angularDistance(*sp[k - 1].orientation);
      largest_step = std::max(largest_step, step);
      EXPECT_LE(step, std::max(sp[k].angular_speed_rad_s, sp[k - 1].angular_speed_rad_s) * 1e-3 * 1.05 + 1e-9);
    }
  }
  EXPECT_GT(on_lines, 500);
  EXPECT_GT(in_blend, 5);
  EXPECT_GT(largest_step, 0.0);
}

}  // namespace
}  // namespace nurbsd::planner
