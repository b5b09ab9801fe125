// LineRunFitter between a list of path items and the planner: which runs of lines become curves
// (short, same settings, small turns), what passes unchanged and in order (rapids, long lines,
// oriented moves, stops, corners), the line a curve reports, bounded runs joined without a kink,
// and every curve within its tolerance of the lines it replaced (brute force, PolylineDistance).

#include <gtest/gtest.h>

#include <cmath>

#include "ListSource.hpp"
#include "PolylineDistance.hpp"
#include "planner/orientation/FixedOrientation.hpp"
#include "planner/blending/LineRunFitter.hpp"
#include "planner/geometry/Line.hpp"
#include "planner/geometry/Nurbs.hpp"

namespace nurbsd::planner {
namespace {

using Eigen::Vector3d;

// A short straight move of the list, for the fitter to collect.
PathItem& add_line(ListSource& src, const Vector3d& a, const Vector3d& b, double feed = 100, int line_no = 0) {
  src.move(std::make_unique<const Line>(a, b), feed, false, line_no);
  return src.items.back();
}

// Points on a circle of radius r about the origin, every `step` mm from angle phi0, rounded to
// 1e-4 mm, as lines numbered first_line + 1, + 2, ...
std::vector<Vector3d> add_arc(ListSource& src, double r, double phi0, int count, double step, int first_line) {
  std::vector<Vector3d> p;
  for (int i = 0; i <= count; ++i) {
    const double phi = phi0 + i * step / r;
    p.emplace_back(std::round(r * std::cos(phi) * 1e4) / 1e4, std::round(r * std::sin(phi) * 1e4) / 1e4, 0);
    if (i > 0) add_line(src, p[i - 1], p[i], 100, first_line + i);
  }
  return p;
}

std::vector<PathItem> drain(PathSource& s) {
  std::vector<PathItem> out;
  while (std::optional<PathItem> i = s.next()) out.push_back(std::move(*i));
  return out;
}

bool is_line(const PathItem& i) { return dynamic_cast<const Line*>(i.curve.get()) != nullptr; }
bool is_nurbs(const PathItem& i) { return dynamic_cast<const Nurbs*>(i.curve.get()) != nullptr; }

TEST(LineRunFitter, ARoundedArcBecomesOneCurveWithinToleranceReportingItsFirstLine) {
  ListSource src;
  const std::vector<Vector3d> p = add_arc(src, 10, 0, 300, 0.01, 100);
  LineRunFitter fitter(src, {});
  const std::vector<PathItem> out = drain(fitter);
  ASSERT_EQ(out.size(), 1u);
  ASSERT_TRUE(is_nurbs(out[0]));
  EXPECT_EQ(out[0].line, 101);
  // Along the curve, each programmed segment's line where the segment's points were fitted.
  ASSERT_TRUE(out[0].lines);
  EXPECT_EQ(out[0].lines->at(0.0), 101);
  EXPECT_EQ(out[0].lines->at(1.0), 400);
  int last = 101;
  for (int i = 0; i <= 300; ++i) {
    const Vector3d x = out[0].curve->point(i / 300.0);
    const int line = out[0].lines->at(i / 300.0);
    EXPECT_GE(line, last);
    last = line;
    // The point lies near the segment that line programmed (points are 0.01 mm apart).
    EXPECT_LT(test::segment_distance(x, p[line - 101], p[line - 100]), 0.005 + 0.01) << i;
  }
  EXPECT_EQ(out[0].feed_mm_s, 100);
  EXPECT_LE(test::polyline_distance(*out[0].curve, p, 2000.0), 0.005 * (1 + 1e-6) + 1e-7);
  EXPECT_NEAR(out[0].table->length(), 3.0, 1e-3);
  EXPECT_EQ(fitter.stats().lines_in, 300u);
  EXPECT_EQ(fitter.stats().lines_fitted, 300u);
  EXPECT_LE(fitter.stats().max_deviation_mm, 0.005);
}

TEST(LineRunFitter, CornersSettingsAndOtherItemsEndRunsAndPassUnchangedInOrder) {
  ListSource src;
  auto run = [&](Vector3d from, const Vector3d& dir, int n, double feed) {
    for (int i = 0; i < n; ++i) add_line(src, from, from + 0.01 * dir, feed), from += 0.01 * dir;
    return from;
  };
  Vector3d at = run({0, 0, 0}, {1, 0, 0}, 10, 100);            // run 1
  at = run(at, {0, 1, 0}, 10, 100);                            // a 90 deg corner: run 2
  at = run(at, {0, 1, 0}, 10, 50);                             // another feed: run 3
  src.items.emplace_back();                                    // a dwell
  at = run(at, {0, 1, 0}, 3, 50);                              // too short a run: lines
  add_line(src, at, at + Vector3d(0, 5, 0)), at += Vector3d(0, 5, 0);  // a long line
  add_line(src, at, at + Vector3d(0, 0.01, 0)).rapid = true, at += Vector3d(0, 0.01, 0);
  for (int i = 0; i < 5; ++i)                                  // oriented moves (a robot's)
    add_line(src, at, at + Vector3d(0.01, 0, 0)).orientation = std::make_unique<FixedOrientation>(Eigen::Quaterniond::Identity()),
        at += Vector3d(0.01, 0, 0);
  LineRunFitter fitter(src, {});
  const std::vector<PathItem> out = drain(fitter);
  ASSERT_EQ(out.size(), 3u + 1 + 3 + 1 + 1 + 5);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(is_nurbs(out[i])) << i;
  EXPECT_EQ(out[2].feed_mm_s, 50);
  EXPECT_FALSE(out[3].curve);
  for (std::size_t i = 4; i < out.size(); ++i) EXPECT_TRUE(is_line(out[i])) << i;
  EXPECT_TRUE(out[8].rapid);
  EXPECT_TRUE(out[9].orientation);
  // The corner is where both curves say it is.
  EXPECT_LT((out[0].curve->point(1.0) - Vector3d(0.1, 0, 0)).norm(), 1e-12);
  EXPECT_LT((out[1].curve->point(0.0) - Vector3d(0.1, 0, 0)).norm(), 1e-12);
}

TEST(LineRunFitter, LongRunsAreCutIntoBoundedCurvesJoinedWithoutAKink) {
  ListSource src;
  const std::vector<Vector3d> p = add_arc(src, 20, 0, 5000, 0.01, 1);  // 50 mm in 5000 lines
  LineRunFitterOptions o;
  o.max_segments = 400;
  LineRunFitter fitter(src, o);
  const std::vector<PathItem> out = drain(fitter);
  ASSERT_EQ(out.size(), 13u);  // ceil(5000 / 400)
  for (std::size_t i = 0; i < out.size(); ++i) {
    ASSERT_TRUE(is_nurbs(out[i])) << i;
    EXPECT_EQ(out[i].line, static_cast<int>(2 + 400 * i));  // the arc's lines are numbered from 2
    const std::span<const Vector3d> lines(p.data() + 400 * i, std::min<std::size_t>(401, p.size() - 400 * i));
    EXPECT_LE(test::polyline_distance(*out[i].curve, lines, 2000.0), o.tolerance_mm * (1 + 1e-6) + 1e-7) << i;
    if (i == 0) continue;
    const Curve& a = *out[i - 1].curve;
    const Curve& b = *out[i].curve;
    EXPECT_LT((a.point(a.u_end()) - b.point(b.u_begin())).norm(), 1e-12);
    const Vector3d t_in = a.derivatives(a.u_end(), 1).d1.normalized(), t_out = b.derivatives(b.u_begin(), 1).d1.normalized();
    EXPECT_LT((t_in - t_out).norm(), 1e-9) << i;  // JunctionSpeedLimit passes kinks below 1e-7
  }
}

TEST(LineRunFitter, TheSmallerOfMachineAndBlendToleranceAndZeroFitsNothing) {
  // Wiggles of 0.003 mm every 0.05 mm (turns of 7 deg): fit within 0.01 mm, not within 0.001.
  auto wiggly = [](ListSource& src, double blend) {
    Vector3d a(0, 0, 0);
    for (int i = 1; i <= 200; ++i) {
      const Vector3d b(0.05 * i, i % 2 ? 0.003 : 0.0, 0);
      add_line(src, a, b).blend_tolerance_mm = blend;
      a = b;
    }
  };
  LineRunFitterOptions tight, loose;
  tight.tolerance_mm = 0.001;
  loose.tolerance_mm = 0.01;
  for (double blend : {0.0, 0.01, 0.02}) {
    ListSource src;
    wiggly(src, blend);
    LineRunFitter fitter(src, loose);
    const std::vector<PathItem> out = drain(fitter);
    ASSERT_EQ(out.size(), 1u) << blend;
    EXPECT_EQ(out[0].blend_tolerance_mm, blend);
  }
  for (const auto& [blend, options] : {std::pair{0.001, loose}, std::pair{0.01, tight}}) {
    ListSource src;
    wiggly(src, blend);
    LineRunFitter fitter(src, options);
    EXPECT_EQ(drain(fitter).size(), 200u) << blend;  // no curve within 0.001: the lines stay
  }
  {
    ListSource src;
    wiggly(src, 0.0);
    LineRunFitter fitter(src, tight);
    EXPECT_EQ(drain(fitter).size(), 200u);  // no curve within 0.001: the lines stay
    EXPECT_EQ(fitter.stats().unfit_runs, 1u);
  }
  {
    ListSource src;
    wiggly(src, 0.0);
    LineRunFitterOptions off;
    off.tolerance_mm = 0.0;
    LineRunFitter fitter(src, off);
    EXPECT_EQ(drain(fitter).size(), 200u);
    EXPECT_EQ(fitter.stats().unfit_runs, 0u);
  }
}

TEST(LineRunFitter, RefusesOptionsOutOfRange) {
  ListSource src;
  LineRunFitterOptions o;
  o.tolerance_mm = -1;
  EXPECT_THROW(LineRunFitter(src, o), std::invalid_argument);
  o = {};
  o.max_turn_rad = 0;
  EXPECT_THROW(LineRunFitter(src, o), std::invalid_argument);
  o = {};
  o.min_segments = 10, o.max_segments = 5;
  EXPECT_THROW(LineRunFitter(src, o), std::invalid_argument);
}

}  // namespace
}  // namespace nurbsd::planner
