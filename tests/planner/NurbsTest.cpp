#include <gtest/gtest.h>

#include <cmath>

#include "ExpectThrowWith.hpp"
#include "FiniteDifference.hpp"
#include "planner/geometry/Nurbs.hpp"
#include "planner/geometry/ReferenceCurves.hpp"

namespace nurbsd::planner {
namespace {

TEST(Nurbs, PaperCircleLiesOnTheCircleOfRadius200) {
  const Nurbs circle = yang_red_circle();
  for (int i = 0; i <= 4000; ++i) {
    const Eigen::Vector3d p = circle.point(i / 4000.0);
    EXPECT_NEAR(std::hypot(p.x(), p.y()), 200.0, 1e-11);
    EXPECT_EQ(p.z(), 0.0);
  }
  EXPECT_LT((circle.point(0.5) - Eigen::Vector3d(-200, 0, 0)).norm(), 1e-12);
  EXPECT_LT((circle.point(1.0) - Eigen::Vector3d(200, 0, 0)).norm(), 1e-12);
}

TEST(Nurbs, BreakpointsAreTheDistinctKnots) {
  EXPECT_EQ(yang_red_circle().breakpoints(), (std::vector<double>{0, 0.25, 0.5, 0.75, 1}));
  EXPECT_EQ(sample_cubic().breakpoints(), (std::vector<double>{0, 0.15, 0.3, 0.55, 0.7, 1}));
}

TEST(Nurbs, CubicBezierMatchesTheBernsteinForm) {
  const std::vector<Eigen::Vector3d> p{{0, 0, 0}, {1, 3, 0}, {4, 3, 2}, {6, -1, 1}};
  const Nurbs bezier(3, p, {}, {0, 0, 0, 0, 1, 1, 1, 1});
  for (double t = 0; t <= 1.0; t += 0.01) {
    const double s = 1 - t;
    const Eigen::Vector3d c = s * s * s * p[0] + 3 * s * s * t * p[1] + 3 * s * t * t * p[2] + t * t * t * p[3];
    const Eigen::Vector3d d1 = 3 * (s * s * (p[1] - p[0]) + 2 * s * t * (p[2] - p[1]) + t * t * (p[3] - p[2]));
    const Eigen::Vector3d d2 = 6 * (s * (p[2] - 2 * p[1] + p[0]) + t * (p[3] - 2 * p[2] + p[1]));
    const Eigen::Vector3d d3 = 6 * (p[3] - 3 * p[2] + 3 * p[1] - p[0]);
    const auto d = bezier.derivatives(t);
    EXPECT_LT((d.point - c).norm(), 1e-13);
    EXPECT_LT((d.d1 - d1).norm(), 1e-12);
    EXPECT_LT((d.d2 - d2).norm(), 1e-12);
    EXPECT_LT((d.d3 - d3).norm(), 1e-12);
  }
}

TEST(Nurbs, DegreeOneIsThePolygon) {
  const std::vector<Eigen::Vector3d> p{{0, 0, 0}, {2, 0, 0}, {2, 5, 0}, {2, 5, 1}};
  const Nurbs poly(1, p, {}, {0, 0, 1, 3, 4, 4});
  EXPECT_LT((poly.point(1.0) - p[1]).norm(), 1e-15);
  EXPECT_LT((poly.point(2.0) - Eigen::Vector3d(2, 2.5, 0)).norm(), 1e-14);
  EXPECT_LT((poly.derivatives(3.5).d1 - Eigen::Vector3d(0, 0, 1)).norm(), 1e-14);
  EXPECT_EQ(poly.breakpoints(), (std::vector<double>{0, 1, 3, 4}));
}

TEST(Nurbs, RationalDerivativesMatchCentralDifferences) {
  for (const Nurbs& curve : {sample_rational_cubic(), yang_red_circle(), sample_cubic()}) {
    const auto breaks = curve.breakpoints();
    for (std::size_t j = 0; j + 1 < breaks.size(); ++j) {
      for (double f : {0.13, 0.5, 0.87}) {  // inside spans: derivatives jump at knots
        const double u = breaks[j] + f * (breaks[j + 1] - breaks[j]);
        const auto d = curve.derivatives(u);
        for (int k = 1; k <= 3; ++k) {
          const Eigen::Vector3d analytic = k == 1 ? d.d1 : k == 2 ? d.d2 : d.d3;
          const Eigen::Vector3d numeric = test::central_difference(curve, u, k, 1e-6);
          EXPECT_LT((analytic - numeric).norm(), 2e-6 * std::max(1.0, analytic.norm())) << "order " << k << " u " << u;
        }
      }
    }
  }
}

TEST(Nurbs, LowerOrderRequestsGiveTheSameLeadingDerivatives) {
  const Nurbs curve = sample_rational_cubic();
  const auto full = curve.derivatives(0.42, 3);
  const auto one = curve.derivatives(0.42, 1);
  EXPECT_EQ(full.point, one.point);
  EXPECT_EQ(full.d1, one.d1);
  EXPECT_EQ(one.d2.norm(), 0.0);
}

TEST(Nurbs, ValidationNamesTheBrokenRule) {
  const std::vector<Eigen::Vector3d> p4{{0, 0, 0}, {1, 1, 0}, {2, 0, 0}, {3, 1, 0}};
  EXPECT_THROW_WITH(Nurbs(0, p4, {}, {0, 0, 0, 0}), std::invalid_argument, "degree 0 is outside 1..5");
  EXPECT_THROW_WITH(Nurbs(6, p4, {}, {}), std::invalid_argument, "degree 6");
  EXPECT_THROW_WITH(Nurbs(3, {{0, 0, 0}, {1, 0, 0}}, {}, {0, 0, 0, 0, 1, 1}), std::invalid_argument,
                    "at least 4");
  EXPECT_THROW_WITH(Nurbs(3, p4, {}, {0, 0, 0, 0, 1, 1, 1}), std::invalid_argument, "7 knots, expected 8");
  EXPECT_THROW_WITH(Nurbs(2, p4, {}, {0, 0, 0, 0.7, 0.5, 1, 1}), std::invalid_argument, "non-decreasing");
  EXPECT_THROW_WITH(Nurbs(2, p4, {}, {0, 0, 0.1, 0.5, 1, 1, 1}), std::invalid_argument, "not clamped");
  EXPECT_THROW_WITH(Nurbs(1, p4, {}, {0, 0, 0.5, 0.5, 1, 1}), std::invalid_argument, "multiplicity 2");
  EXPECT_THROW_WITH(Nurbs(2, p4, {1, 1, 0, 1}, {0, 0, 0, 0.5, 1, 1, 1}), std::invalid_argument,
                    "weight 2 is 0");
  EXPECT_THROW_WITH(Nurbs(2, p4, {1, 1, 1}, {0, 0, 0, 0.5, 1, 1, 1}), std::invalid_argument, "3 weights");
  EXPECT_THROW_WITH(Nurbs(2, p4, {1, INFINITY, 1, 1}, {0, 0, 0, 0.5, 1, 1, 1}), std::invalid_argument,
                    "weight 1 is not finite");
  auto bad = p4;
  bad[2].y() = NAN;
  EXPECT_THROW_WITH(Nurbs(2, bad, {}, {0, 0, 0, 0.5, 1, 1, 1}), std::invalid_argument, "control point 2");
  EXPECT_THROW_WITH(Nurbs(2, p4, {}, {0, 0, 0, NAN, 1, 1, 1}), std::invalid_argument, "knot 3 is not finite");
  EXPECT_THROW_WITH(Nurbs(2, p4, {}, {0, 0, 0, 1, 1, 1, 1}), std::invalid_argument, "strictly between");
  EXPECT_THROW_WITH(Nurbs(3, p4, {}, {1, 1, 1, 1, 1, 1, 1, 1}), std::invalid_argument, "empty parameter range");
  EXPECT_NO_THROW(Nurbs(2, p4, {}, {0, 0, 0, 0.5, 1, 1, 1}));
}

}  // namespace
}  // namespace nurbsd::planner
