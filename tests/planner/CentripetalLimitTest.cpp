#include <gtest/gtest.h>

#include <cmath>

#include "ExpectThrowWith.hpp"
#include "planner/limits/CentripetalLimit.hpp"

namespace nurbsd::planner {
namespace {

TEST(CentripetalLimit, SpeedIsSquareRootOfAccelerationOverCurvature) {
  const CentripetalLimit limit(2000.0);
  EXPECT_NEAR(limit.max_speed(0.005), std::sqrt(2000.0 * 200.0), 1e-9);
  EXPECT_NEAR(limit.max_curvature(100.0), 0.2, 1e-15);
  EXPECT_TRUE(std::isinf(limit.max_speed(0.0)));
}

TEST(CentripetalLimit, RejectsANonPositiveAcceleration) {
  EXPECT_THROW_WITH(CentripetalLimit(0.0), std::invalid_argument, "acceleration");
}

}  // namespace
}  // namespace nurbsd::planner
