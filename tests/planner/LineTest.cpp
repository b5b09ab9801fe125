#include <gtest/gtest.h>

#include "ExpectThrowWith.hpp"
#include "planner/arclength/ArcLengthTable.hpp"
#include "planner/geometry/Line.hpp"

namespace nurbsd::planner {
namespace {

TEST(Line, PointAndDerivativesAreTheStraightSegment) {
  const Eigen::Vector3d a(1, -2, 3), b(7, 4, -5);
  const Line line(a, b);
  for (double u : {0.0, 0.1, 0.5, 0.93, 1.0}) {
    const auto d = line.derivatives(u);
    EXPECT_LT((d.point - (a + u * (b - a))).norm(), 1e-14);
    EXPECT_LT((d.d1 - (b - a)).norm(), 1e-14);
    EXPECT_EQ(d.d2.norm(), 0.0);
    EXPECT_EQ(d.d3.norm(), 0.0);
  }
  EXPECT_LT((line.point(-1.0) - a).norm(), 1e-14) << "outside the range the nearer end";
  EXPECT_LT((line.point(2.0) - b).norm(), 1e-14);
}

TEST(Line, ArcLengthTableMeasuresTheDistance) {
  const Line line({0, 0, 0}, {3, 4, 12});
  const ArcLengthTable table(line);
  EXPECT_NEAR(table.length(), 13.0, 1e-12);
  EXPECT_NEAR(table.length_at(0.25), 3.25, 1e-12);
  EXPECT_EQ(table.intervals().front().k_max, 0.0);
}

TEST(Line, RejectsDegenerateSegments) {
  EXPECT_THROW_WITH(Line({1, 1, 1}, {1, 1, 1}), std::invalid_argument, "coincide");
  EXPECT_THROW_WITH(Line({0, 0, 0}, {NAN, 0, 0}), std::invalid_argument, "finite");
}

}  // namespace
}  // namespace nurbsd::planner
