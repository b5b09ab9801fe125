// Corners inside one curve (InnerCorners), the derivatives beside a point where C' vanishes
// (DerivativesBeside), and a move split at its corners (InnerCornerSplit), against closed forms: the
// tangents of the control polygon's legs at a knot where the curve passes through a control point.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "planner/arclength/ArcLengthTable.hpp"
#include "planner/geometry/CurveFrame.hpp"
#include "planner/geometry/DerivativesBeside.hpp"
#include "planner/geometry/InnerCorners.hpp"
#include "planner/geometry/Nurbs.hpp"
#include "planner/geometry/ReferenceCurves.hpp"
#include "planner/geometry/TrimmedCurve.hpp"
#include "planner/trajectory/InnerCornerSplit.hpp"

namespace nurbsd::planner {
namespace {

const Eigen::Vector3d g54(300, 300, -75);  // the gantry's G54 origin in machine coordinates

// Two straight legs, +X then +Y, meeting at (50, 0) at the double knot 0.5 of a quadratic.
std::shared_ptr<const Nurbs> double_knot(const Eigen::Vector3d& turn_to = {50, 25, 0}) {
  return std::make_shared<Nurbs>(2, std::vector<Eigen::Vector3d>{g54, g54 + Eigen::Vector3d(25, 0, 0), g54 + Eigen::Vector3d(50, 0, 0),
                                                                  g54 + turn_to, g54 + 2.0 * turn_to - Eigen::Vector3d(50, 0, 0)},
                                 std::vector<double>{}, std::vector<double>{0, 0, 0, 0.5, 0.5, 1, 1, 1});
}

// LinuxCNC's G5.2 of the same corner: uniform knots (0 0 0 1 2 3 4 4 4), the corner point given twice.
std::shared_ptr<const Nurbs> repeated_point() {
  std::vector<Eigen::Vector3d> p{{0, 0, 0}, {25, 0, 0}, {50, 0, 0}, {50, 0, 0}, {50, 25, 0}, {50, 50, 0}};
  for (Eigen::Vector3d& q : p) q += g54;
  return std::make_shared<Nurbs>(2, p, std::vector<double>{}, std::vector<double>{0, 0, 0, 1, 2, 3, 4, 4, 4});
}

TEST(InnerCorners, ADoubleKnotOfAQuadraticBetweenLegsThatTurnIsACorner) {
  EXPECT_EQ(inner_corners(*double_knot()), std::vector<double>{0.5});
  // The same knot where the legs line up: C0 in the parameter, but no turn of the path.
  EXPECT_TRUE(inner_corners(*double_knot({75, 0, 0})).empty());
}

TEST(InnerCorners, ARepeatedControlPointOfAUniformQuadraticIsACorner) {
  EXPECT_EQ(inner_corners(*repeated_point()), std::vector<double>{2.0});
}

TEST(InnerCorners, SmoothKnotsAreNoCorners) {
  EXPECT_TRUE(inner_corners(sample_cubic()).empty());
  EXPECT_TRUE(inner_corners(sample_rational_cubic()).empty());
}

TEST(InnerCorners, EveryKnotOfAPolylineIsACorner) {
  const Nurbs polyline(1, {{0, 0, 0}, {10, 0, 0}, {10, 10, 0}, {20, 10, 0}}, {}, {0, 0, 1, 2, 3, 3});
  EXPECT_EQ(inner_corners(polyline), (std::vector<double>{1, 2}));
}

TEST(TrimmedCurve, EndingAtACornerKnotTakesThePieceBeforeIt) {
  const auto base = double_knot();
  const TrimmedCurve before(base, 0.0, 0.5), after(base, 0.5, 1.0);
  EXPECT_NEAR((before.point(0.5) - (g54 + Eigen::Vector3d(50, 0, 0))).norm(), 0.0, 1e-12);
  EXPECT_NEAR(before.derivatives(0.5, 1).d1.normalized().x(), 1.0, 1e-12) << "the leg along +X";
  EXPECT_NEAR(after.derivatives(0.5, 1).d1.normalized().y(), 1.0, 1e-12) << "the leg along +Y";
  // What the base gives at the knot itself: the span that begins there.
  EXPECT_NEAR(base->derivatives(0.5, 1).d1.normalized().y(), 1.0, 1e-12);
}

TEST(DerivativesBeside, WhereCPrimeVanishesTheCurvatureIsNotRounding) {
  // Both legs are straight: curvature 0 on either side of the repeated point.
  const auto curve = repeated_point();
  const double rounding = curvature(curve->derivatives(2.0 - 1e-9, 2)) + curvature(curve->derivatives(2.0 + 1e-9, 2));
  EXPECT_GT(rounding, 1.0) << "the hair off the knot no longer shows the rounding this guards against";
  EXPECT_LT(curvature(derivatives_beside(*curve, 2.0, 1.0, 1e-9)), 1e-6);
  EXPECT_LT(curvature(derivatives_beside(*curve, 2.0, 3.0, 1e-9)), 1e-6);
  EXPECT_NEAR(derivatives_beside(*curve, 2.0, 1.0, 0.0).d1.normalized().x(), 1.0, 1e-9);
  EXPECT_NEAR(derivatives_beside(*curve, 2.0, 3.0, 0.0).d1.normalized().y(), 1.0, 1e-9);
  // An ordinary point is measured where asked.
  EXPECT_EQ(parameter_beside(*curve, 0.5, 1.0, 1e-9), 0.5 + 1e-9);
  // The arc-length table's curvature maxima: zero along the straight legs, not the rounding at the point.
  const ArcLengthTable table(*curve);
  for (const ArcLengthInterval& in : table.intervals()) EXPECT_LT(in.k_max, 1e-6) << "u " << in.u0 << ".." << in.u1;
}

TEST(InnerCornerSplit, AMoveBecomesItsPiecesBetweenTheCorners) {
  PathItem item;
  auto curve = std::make_unique<const Nurbs>(*double_knot());
  item.table = std::make_unique<const ArcLengthTable>(*curve);
  item.curve = std::move(curve);
  item.feed_mm_s = 42.0;
  item.blend_tolerance_mm = 0.05;
  item.exact_stop = true;
  item.line = 7;
  item.offset_mm = g54;
  const std::vector<PathItem> pieces = split_at_inner_corners(std::move(item));
  ASSERT_EQ(pieces.size(), 2u);
  const double leg = 50.0;  // each straight leg
  for (std::size_t k = 0; k < 2; ++k) {
    const PathItem& p = pieces[k];
    EXPECT_NEAR(p.table->length(), leg, 1e-9);
    EXPECT_EQ(p.feed_mm_s, 42.0);
    EXPECT_EQ(p.blend_tolerance_mm, 0.05);
    EXPECT_TRUE(p.exact_stop);
    EXPECT_EQ(p.line, 7);
    EXPECT_EQ(p.offset_mm, g54);
  }
  EXPECT_EQ(pieces[0].curve->u_end(), 0.5);
  EXPECT_EQ(pieces[1].curve->u_begin(), 0.5);
  // A curve without a corner, a stop: as they came.
  PathItem smooth;
  auto cubic = std::make_unique<const Nurbs>(sample_cubic());
  smooth.table = std::make_unique<const ArcLengthTable>(*cubic);
  smooth.curve = std::move(cubic);
  EXPECT_EQ(split_at_inner_corners(std::move(smooth)).size(), 1u);
  EXPECT_EQ(split_at_inner_corners(PathItem{}).size(), 1u);
}

}  // namespace
}  // namespace nurbsd::planner
