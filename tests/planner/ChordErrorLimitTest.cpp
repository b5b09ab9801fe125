#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "ExpectThrowWith.hpp"
#include "planner/limits/ChordErrorLimit.hpp"

namespace nurbsd::planner {
namespace {

TEST(ChordErrorLimit, PaperErrorAnalysisCurvatureLimits) {
  // Yang & Red, error analysis: 150 mm/s at 75 Hz with d = 0.05 mm, and 50 mm/s at 100 Hz with d = 0.02 mm.
  EXPECT_NEAR(ChordErrorLimit(1.0 / 75, 0.05).max_curvature(150.0), 0.0998, 5e-5);
  EXPECT_NEAR(ChordErrorLimit(1.0 / 100, 0.02).max_curvature(50.0), 0.6359, 5e-5);
}

TEST(ChordErrorLimit, SpeedAndCurvatureLimitsAreInverse) {
  const ChordErrorLimit limit(1e-3, 0.005);
  for (double v : {1.0, 40.0, 250.0, 3000.0}) EXPECT_NEAR(limit.max_speed(limit.max_curvature(v)), v, 1e-9 * v);
  for (double k : {1e-4, 0.01, 0.5, 10.0}) EXPECT_NEAR(limit.max_curvature(limit.max_speed(k)), k, 1e-9 * k);
}

TEST(ChordErrorLimit, StepAtTheLimitHasTheToleratedSagitta) {
  for (double d : {0.001, 0.005, 0.05}) {
    const ChordErrorLimit limit(1.0 / 75, d);
    for (double radius : {2.0, 20.0, 200.0}) {
      const double step = limit.max_speed(1.0 / radius) * limit.cycle();  // arc length per cycle
      const double sagitta = radius * (1 - std::cos(step / (2 * radius)));  // of that arc's chord
      EXPECT_LE(sagitta, d * (1 + 1e-12));
      if (d <= 0.01 * radius) {
        EXPECT_GE(sagitta, 0.99 * d) << "the bound is tight for d << R";
      }
    }
  }
}

TEST(ChordErrorLimit, StraightAndTinyRadii) {
  const ChordErrorLimit limit(0.01, 0.1);
  EXPECT_TRUE(std::isinf(limit.max_speed(0.0)));
  EXPECT_TRUE(std::isinf(limit.max_curvature(0.0)));
  // Radius 0.05 < d: any chord up to the diameter is within tolerance.
  EXPECT_NEAR(limit.max_speed(20.0), 0.1 / 0.01, 1e-12);
}

TEST(ChordErrorLimit, RejectsNonPositiveSettings) {
  EXPECT_THROW_WITH(ChordErrorLimit(0.0, 0.01), std::invalid_argument, "cycle");
  EXPECT_THROW_WITH(ChordErrorLimit(0.001, -1.0), std::invalid_argument, "tolerance");
}

}  // namespace
}  // namespace nurbsd::planner
