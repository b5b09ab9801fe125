#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "planner/blending/CurveDeviation.hpp"
#include "planner/geometry/Line.hpp"
#include "planner/limits/SampledMaximum.hpp"

namespace nurbsd::planner {
namespace {

TEST(SampledMaximum, RefinesAPeakBetweenSamples) {
  // Peak at 0.3137 (not on the 8-sample grid) of a narrow bump: the samples alone miss it by far.
  const auto f = [](double t) { return 1.0 / (1.0 + 400.0 * (t - 0.3137) * (t - 0.3137)); };
  const SampledPeak peak = sampled_maximum(f, 0.0, 1.0, 8);
  EXPECT_NEAR(peak.at, 0.3137, 2.5e-6);  // the bracket of 0.25 after 24 golden steps
  EXPECT_NEAR(peak.value, 1.0, 1e-8);
  EXPECT_LT(f(0.25), 0.4) << "the nearest sample is far below the peak";
}

TEST(SampledMaximum, FindsAMaximumAtTheEnd) {
  const SampledPeak peak = sampled_maximum([](double t) { return t * t; }, -1.0, 2.0, 16);
  EXPECT_EQ(peak.at, 2.0);
  EXPECT_EQ(peak.value, 4.0);
}

TEST(HausdorffDistance, OfTwoSegmentsIsTheFartherEndsOffset) {
  // Segment a on the x axis [0, 10]; b from (2, 1) to (12, 3): farthest b from a is (12, 3) -> (10, 0),
  // sqrt(4 + 9); farthest a from b is (0, 0) -> (2, 1), sqrt(5).
  const Line a({0, 0, 0}, {10, 0, 0});
  const Line b({2, 1, 0}, {12, 3, 0});
  const std::array<CurvePiece, 1> pa{CurvePiece{&a, 0.0, 1.0}};
  const std::array<CurvePiece, 1> pb{CurvePiece{&b, 0.0, 1.0}};
  EXPECT_NEAR(hausdorff_distance(pa, pb, 8), std::sqrt(13.0), 1e-12);
  EXPECT_NEAR(hausdorff_distance(pb, pa, 8), std::sqrt(13.0), 1e-12);
}

TEST(PieceDistance, FindsTheFootBetweenSamples) {
  const Line a({0, 0, 0}, {10, 0, 0});
  const PieceDistance distance(CurvePiece{&a, 0.0, 1.0}, 4);
  EXPECT_NEAR(distance({3.3, 0.7, -0.2}), std::hypot(0.7, 0.2), 1e-14);
  EXPECT_NEAR(distance({-3, 4, 0}), 5.0, 1e-14) << "beyond the piece: its end";
}

}  // namespace
}  // namespace nurbsd::planner
