#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "ExpectThrowWith.hpp"
#include "planner/geometry/CircularArc.hpp"
#include "planner/geometry/ReferenceCurves.hpp"
#include "planner/geometry/TrimmedCurve.hpp"

namespace nurbsd::planner {
namespace {

TEST(TrimmedCurve, EvaluatesTheBaseInItsOwnParametrisation) {
  const auto base = std::make_shared<Nurbs>(sample_rational_cubic());
  const TrimmedCurve trimmed(base, 0.2, 0.7);
  EXPECT_EQ(trimmed.u_begin(), 0.2);
  EXPECT_EQ(trimmed.u_end(), 0.7);
  // 0.7 is a knot of the base: the trim's end is the span before it, one ulp below (InnerCornerSplit).
  const double end_inside = std::nextafter(0.7, 0.0);
  for (double u : {0.2, 0.35, 0.5, 0.7}) {
    const auto a = trimmed.derivatives(u);
    const auto b = base->derivatives(u == 0.7 ? end_inside : u);
    EXPECT_EQ(a.point, b.point);
    EXPECT_EQ(a.d1, b.d1);
    EXPECT_EQ(a.d2, b.d2);
    EXPECT_EQ(a.d3, b.d3);
  }
  EXPECT_EQ(trimmed.point(0.0), base->point(0.2)) << "outside the range the nearer end, as every curve";
  EXPECT_EQ(trimmed.point(0.9), base->point(end_inside));
}

TEST(TrimmedCurve, KeepsTheBaseBreakpointsInside) {
  const auto base = std::make_shared<Nurbs>(sample_cubic());
  const TrimmedCurve trimmed(base, 0.1, 0.65);
  std::vector<double> expected{0.1};
  for (double b : base->breakpoints())
    if (b > 0.1 && b < 0.65) expected.push_back(b);
  expected.push_back(0.65);
  ASSERT_GT(expected.size(), 2u) << "the sample must have knots inside the trim";
  EXPECT_EQ(trimmed.breakpoints(), expected);
}

TEST(TrimmedCurve, TrimsOfTrimsShareTheBase) {
  const auto base = std::make_shared<CircularArc>(Eigen::Vector3d(10, 0, 0), Eigen::Vector3d(0, 10, 0),
                                                  Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(),
                                                  ArcDirection::counter_clockwise);
  const auto once = std::make_shared<TrimmedCurve>(base, 0.0, 0.8);
  const TrimmedCurve twice(once, 0.3, 0.8);
  EXPECT_EQ(twice.base().get(), base.get());
  EXPECT_EQ(twice.point(0.5), base->point(0.5));
}

TEST(TrimmedCurve, RejectsBadRanges) {
  const auto base = std::make_shared<Nurbs>(sample_cubic());
  EXPECT_THROW_WITH(TrimmedCurve(base, 0.5, 0.5), std::invalid_argument, "empty range");
  EXPECT_THROW_WITH(TrimmedCurve(base, -0.1, 0.5), std::invalid_argument, "leaves the base curve's range");
  EXPECT_THROW_WITH(TrimmedCurve(nullptr, 0.0, 0.5), std::invalid_argument, "no base curve");
}

}  // namespace
}  // namespace nurbsd::planner
