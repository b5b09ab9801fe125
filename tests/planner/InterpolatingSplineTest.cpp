#include <gtest/gtest.h>

#include <cmath>

#include "planner/geometry/InterpolatingSpline.hpp"

namespace nurbsd::planner {
namespace {

TEST(InterpolatingSpline, CubicPassesThroughEveryPointAtItsCentripetalParameter) {
  const std::vector<Eigen::Vector3d> pts = {{0, 0, 0}, {10, 5, 0}, {20, 0, 3}, {30, -8, 3}, {35, 0, 0}, {50, 2, 1}};
  const InterpolatingSpline s = interpolate_points(pts);
  EXPECT_EQ(s.curve.degree(), 3);
  ASSERT_EQ(s.parameters.size(), pts.size());
  // Centripetal parameters by hand: cumulative sqrt of chord lengths, normalised.
  std::vector<double> u{0};
  for (size_t k = 1; k < pts.size(); ++k) u.push_back(u.back() + std::sqrt((pts[k] - pts[k - 1]).norm()));
  for (size_t k = 0; k < pts.size(); ++k) {
    EXPECT_NEAR(s.parameters[k], u[k] / u.back(), 1e-15);
    EXPECT_LT((s.curve.point(s.parameters[k]) - pts[k]).norm(), 1e-10) << k;
  }
  // Averaged knots (Piegl & Tiller 9.8): interior knot j+3 = mean of u_j..u_j+2.
  const auto& knots = s.curve.knots();
  ASSERT_EQ(knots.size(), pts.size() + 4);
  EXPECT_NEAR(knots[4], (s.parameters[1] + s.parameters[2] + s.parameters[3]) / 3, 1e-15);
  EXPECT_NEAR(knots[5], (s.parameters[2] + s.parameters[3] + s.parameters[4]) / 3, 1e-15);
}

TEST(InterpolatingSpline, FourPointsOnACubicReproduceIt) {
  // Cubic interpolation is exact for a polynomial cubic when its parameter is the curve's: points of
  // y = x^3 at equal x and equal chords would not be, so use a straight line traversed unevenly.
  const std::vector<Eigen::Vector3d> pts = {{0, 0, 0}, {1, 2, 3}, {4, 8, 12}, {9, 18, 27}};
  const InterpolatingSpline s = interpolate_points(pts);
  for (double u = 0; u <= 1.0; u += 0.05) {
    const Eigen::Vector3d p = s.curve.point(u);
    EXPECT_LT(p.cross(Eigen::Vector3d(1, 2, 3)).norm(), 1e-9) << "stays on the line through the points";
  }
}

TEST(InterpolatingSpline, FewPointsLowerTheDegree) {
  EXPECT_EQ(interpolate_points({{0, 0, 0}, {1, 0, 0}}).curve.degree(), 1);
  const InterpolatingSpline three = interpolate_points({{0, 0, 0}, {1, 1, 0}, {2, 0, 0}});
  EXPECT_EQ(three.curve.degree(), 2);
  EXPECT_LT((three.curve.point(three.parameters[1]) - Eigen::Vector3d(1, 1, 0)).norm(), 1e-12);
}

TEST(InterpolatingSpline, RepeatedPointIsRefused) {
  EXPECT_THROW(interpolate_points({{0, 0, 0}, {1, 0, 0}, {1, 0, 0}}), std::invalid_argument);
  EXPECT_THROW(interpolate_points({{0, 0, 0}}), std::invalid_argument);
}

}  // namespace
}  // namespace nurbsd::planner
