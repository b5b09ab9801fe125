#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "planner/geometry/CircularArc.hpp"
#include "planner/geometry/CurveFrame.hpp"
#include "planner/geometry/Line.hpp"
#include "planner/geometry/ReferenceCurves.hpp"

namespace nurbsd::planner {
namespace {

void expect_orthonormal(const CurveFrame& f) {
  EXPECT_NEAR(f.tangent.norm(), 1.0, 1e-12);
  EXPECT_NEAR(f.normal.norm(), 1.0, 1e-12);
  EXPECT_NEAR(f.binormal.norm(), 1.0, 1e-12);
  EXPECT_NEAR(f.tangent.dot(f.normal), 0.0, 1e-12);
  EXPECT_LT((f.tangent.cross(f.normal) - f.binormal).norm(), 1e-12) << "right-handed";
}

TEST(CurveFrame, PaperCircleHasCurvatureOneOver200AndNormalToTheCentre) {
  const Nurbs circle = yang_red_circle();
  for (int i = 0; i < 1000; ++i) {
    const auto d = circle.derivatives(i / 1000.0, 2);
    const CurveFrame f = CurveFrame::at(d);
    EXPECT_NEAR(curvature(d), 1.0 / 200.0, 1e-14);
    EXPECT_NEAR(f.curvature, 1.0 / 200.0, 1e-14);
    EXPECT_LT((f.normal + d.point / 200.0).norm(), 1e-11);
    EXPECT_LT((f.binormal - Eigen::Vector3d(0, 0, 1)).norm(), 1e-12) << "counter-clockwise about +Z";
    expect_orthonormal(f);
  }
}

TEST(CurveFrame, HelixCurvatureIsRadiusOverRadiusSquaredPlusPitchSquared) {
  const double r = 8.0, rise = 30.0, sweep = 3 * std::numbers::pi;
  const CircularArc helix({r, 0, 0}, {-r, 0, rise}, {0, 0, 0}, {0, 0, 1}, ArcDirection::counter_clockwise, 1);
  const double c = rise / sweep;  // rise per radian
  for (double u = 0; u <= 1.0; u += 0.1) {
    const CurveFrame f = CurveFrame::at(helix.derivatives(u, 2));
    EXPECT_NEAR(f.curvature, r / (r * r + c * c), 1e-14);
    const Eigen::Vector3d p = helix.point(u);
    EXPECT_LT((f.normal + Eigen::Vector3d(p.x(), p.y(), 0) / r).norm(), 1e-12) << "normal points at the axis";
    expect_orthonormal(f);
  }
}

TEST(CurveFrame, StraightLineHasZeroCurvatureAndStillAFrame) {
  const CurveFrame f = CurveFrame::at(Line({0, 0, 0}, {1, 2, 3}).derivatives(0.3, 2));
  EXPECT_EQ(f.curvature, 0.0);
  EXPECT_LT((f.tangent - Eigen::Vector3d(1, 2, 3).normalized()).norm(), 1e-15);
  expect_orthonormal(f);
}

TEST(CurveFrame, RationalCubicFrameIsOrthonormal) {
  const Nurbs curve = sample_rational_cubic();
  for (int i = 0; i <= 200; ++i) expect_orthonormal(CurveFrame::at(curve.derivatives(i / 200.0, 2)));
}

}  // namespace
}  // namespace nurbsd::planner
