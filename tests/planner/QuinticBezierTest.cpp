#include <gtest/gtest.h>

#include "FiniteDifference.hpp"
#include "planner/geometry/QuinticBezier.hpp"

namespace nurbsd::planner {
namespace {

const std::array<Eigen::Vector3d, 6> points{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 2, -1), Eigen::Vector3d(3, -1, 2),
                                            Eigen::Vector3d(4, 4, 0), Eigen::Vector3d(7, 1, 1), Eigen::Vector3d(8, -2, 3)};

TEST(QuinticBezier, AgreesWithTheNurbsEvaluationOfItsControlPolygon) {
  const QuinticBezier bezier(points);
  const Nurbs nurbs = bezier.as_nurbs();  // de Boor basis functions, checked against OpenCASCADE
  for (int i = 0; i <= 200; ++i) {
    const double u = i / 200.0;
    const CurveDerivatives a = bezier.derivatives(u);
    const CurveDerivatives b = nurbs.derivatives(u);
    EXPECT_LT((a.point - b.point).norm(), 1e-12) << u;
    EXPECT_LT((a.d1 - b.d1).norm(), 1e-11) << u;
    EXPECT_LT((a.d2 - b.d2).norm(), 1e-10) << u;
    EXPECT_LT((a.d3 - b.d3).norm(), 1e-9) << u;
  }
}

TEST(QuinticBezier, InterpolatesTheEndsAndItsDerivativesAreItsOwnDifferences) {
  const QuinticBezier bezier(points);
  EXPECT_LT((bezier.point(0.0) - points[0]).norm(), 1e-15);
  EXPECT_LT((bezier.point(1.0) - points[5]).norm(), 1e-13);
  EXPECT_LT((bezier.derivatives(0.0, 1).d1 - 5.0 * (points[1] - points[0])).norm(), 1e-13);
  for (double u : {0.1, 0.5, 0.77}) {
    for (int k = 1; k <= 3; ++k) {
      const CurveDerivatives d = bezier.derivatives(u);
      const Eigen::Vector3d exact = k == 1 ? d.d1 : k == 2 ? d.d2 : d.d3;
      EXPECT_LT((test::central_difference(bezier, u, k, 1e-5) - exact).norm(), 1e-6 * (1 + exact.norm())) << u << " " << k;
    }
  }
}

}  // namespace
}  // namespace nurbsd::planner
