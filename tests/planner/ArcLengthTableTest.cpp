#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <numbers>

#include "ExpectThrowWith.hpp"
#include "planner/arclength/ArcLengthTable.hpp"
#include "planner/geometry/CurveFrame.hpp"
#include "planner/geometry/ReferenceCurves.hpp"

namespace nurbsd::planner {
namespace {

// Arc length along the paper's circle from (200, 0): the angle swept times the radius.
double circle_length_at(const Nurbs& circle, double u) {
  const Eigen::Vector3d p = circle.point(u);
  double angle = std::atan2(p.y(), p.x());
  if (angle < 0.0 || (angle == 0.0 && u > 0.5)) angle += 2 * std::numbers::pi;
  return 200.0 * angle;
}

// Composite Simpson on |C'| with many panels per span: a second, slow quadrature.
double simpson_length(const Curve& c, int panels_per_span) {
  const auto breaks = c.breakpoints();
  double sum = 0.0;
  for (std::size_t j = 0; j + 1 < breaks.size(); ++j) {
    const double h = (breaks[j + 1] - breaks[j]) / panels_per_span;
    for (int i = 0; i < panels_per_span; ++i) {
      const double a = breaks[j] + i * h;
      sum += h / 6 * (c.derivatives(a, 1).d1.norm() + 4 * c.derivatives(a + h / 2, 1).d1.norm() +
                      c.derivatives(a + h, 1).d1.norm());
    }
  }
  return sum;
}

TEST(ArcLengthTable, PaperCircleLengthIsTwoPiTimes200Within1e7) {
  const Nurbs circle = yang_red_circle();
  const ArcLengthTable table(circle);
  const double exact = 2 * std::numbers::pi * 200.0;  // 1256.6370614359 mm
  std::cout << "paper circle: length " << std::setprecision(15) << table.length() << " mm, error "
            << table.length() - exact << " mm, " << table.intervals().size() << " intervals\n";
  EXPECT_NEAR(table.length(), exact, 1e-7);
  EXPECT_EQ(table.span_count(), 4u);
}

TEST(ArcLengthTable, LengthAtMatchesTheAngleOnTheCircle) {
  const Nurbs circle = yang_red_circle();
  const ArcLengthTable table(circle);
  double worst = 0.0, worst_reference = 0.0;
  for (int i = 0; i <= 5000; ++i) {
    const double u = i / 5000.0;
    const double exact = circle_length_at(circle, u);
    worst = std::max(worst, std::abs(table.length_at(u) - exact));
    worst_reference = std::max(worst_reference, std::abs(table.reference_length_at(u) - exact));
  }
  std::cout << "s(u) error on the circle: 3-point " << worst << " mm, reference " << worst_reference << " mm\n";
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(worst_reference, 1e-9);
}

TEST(ArcLengthTable, CubicLengthsAgreeWithCompositeSimpson) {
  for (const Nurbs& curve : {sample_cubic(), sample_rational_cubic()}) {
    const ArcLengthTable table(curve);
    EXPECT_NEAR(table.length(), simpson_length(curve, 20000), 1e-8);
  }
}

TEST(ArcLengthTable, IntervalsTileTheCurveInOrder) {
  const Nurbs curve = sample_rational_cubic();
  const ArcLengthTable table(curve);
  const auto& ivs = table.intervals();
  EXPECT_EQ(ivs.front().u0, curve.u_begin());
  EXPECT_EQ(ivs.back().u1, curve.u_end());
  EXPECT_EQ(ivs.front().s0, 0.0);
  for (std::size_t i = 0; i < ivs.size(); ++i) {
    EXPECT_LT(ivs[i].u0, ivs[i].u1);
    EXPECT_LT(ivs[i].s0, ivs[i].s1);
    if (i > 0) {
      EXPECT_EQ(ivs[i].u0, ivs[i - 1].u1);
      EXPECT_EQ(ivs[i].s0, ivs[i - 1].s1);
      EXPECT_GE(ivs[i].span, ivs[i - 1].span);
    }
    EXPECT_EQ(table.interval_at_u(0.5 * (ivs[i].u0 + ivs[i].u1)), i);
    EXPECT_EQ(table.interval_at_s(0.5 * (ivs[i].s0 + ivs[i].s1)), i);
  }
}

TEST(ArcLengthTable, IntervalCurvatureMaximaBoundTheCurvature) {
  const Nurbs curve = sample_rational_cubic();
  ArcLengthTable::Options options;
  options.max_interval_length = 5.0;
  const ArcLengthTable table(curve, options);
  double overall = 0.0;
  for (const auto& iv : table.intervals()) {
    EXPECT_LE(iv.s1 - iv.s0, 5.0 * (1 + 1e-12));
    double dense = 0.0;
    for (int i = 0; i < 400; ++i) dense = std::max(dense, curvature(curve.derivatives(iv.u0 + (iv.u1 - iv.u0) * i / 400.0, 2)));
    EXPECT_GE(iv.k_max, dense * (1 - 1e-9)) << "interval at s " << iv.s0;
    EXPECT_LE(iv.k_max, dense * 1.01 + 1e-12) << "the maximum, not an overestimate";
    overall = std::max(overall, iv.k_max);
  }
  EXPECT_EQ(table.max_curvature(0.0, table.length()), overall);
  const Nurbs circle = yang_red_circle();
  const ArcLengthTable circle_table(circle);
  for (const auto& iv : circle_table.intervals()) EXPECT_NEAR(iv.k_max, 1.0 / 200.0, 1e-14);
}

TEST(ArcLengthTable, RejectsABadTolerance) {
  const Nurbs circle = yang_red_circle();
  ArcLengthTable::Options options;
  options.tolerance = 0.0;
  EXPECT_THROW_WITH(ArcLengthTable(circle, options), std::invalid_argument, "tolerance");
}

}  // namespace
}  // namespace nurbsd::planner
