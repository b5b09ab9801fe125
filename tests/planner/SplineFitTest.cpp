// SplineFit on random noisy polylines (property test): whenever it returns a curve, that curve is
// within the tolerance of every programmed point and segment, measured densely by brute force
// here; it returns one for smooth shapes with noise well under the tolerance, none when the noise
// is larger than the tolerance; the ends are the programmed ends and a start tangent is kept.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "PolylineDistance.hpp"
#include "planner/blending/SplineFit.hpp"

namespace nurbsd::planner {
namespace {

using Eigen::Vector3d;

struct Case {
  std::vector<Vector3d> points;
  double tolerance = 0.005;
  bool smooth = true;  // the chords lie within a quarter of the tolerance of the shape (sag k h^2 / 8)
};

// A random smooth shape (helix arc or a wave) cut into chords of random spacing, rounded to
// 1e-3 or 1e-4 mm as CAM posts print them, plus noise of up to a third of the tolerance.
Case random_case(std::mt19937& rng) {
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  Case c;
  c.tolerance = std::array{0.002, 0.005, 0.01}[rng() % 3];
  const double spacing = std::exp(std::log(0.005) + uni(rng) * std::log(0.5 / 0.005));
  const double length = 2.0 + 18.0 * uni(rng);
  const bool wave = rng() % 2;
  const double radius = 3.0 + 57.0 * uni(rng), phase = 2 * M_PI * uni(rng), pitch = 0.2 * (uni(rng) - 0.5);
  const double amplitude = 0.5 + 2.0 * uni(rng), wavelength = 8.0 + 20.0 * uni(rng);
  const double grid = rng() % 2 ? 1e-3 : 1e-4;
  const double noise = c.tolerance / 3 - grid;
  const double k_max = wave ? amplitude * std::pow(2 * M_PI / wavelength, 2) : 1 / radius;
  c.smooth = k_max * spacing * spacing / 8 <= c.tolerance / 4;
  const int n = static_cast<int>(std::ceil(length / spacing));
  for (int i = 0; i <= n; ++i) {
    const double s = length * i / n;
    Vector3d p = wave ? Vector3d(s, amplitude * std::sin(2 * M_PI * s / wavelength + phase), 0.1 * s)
                      : Vector3d(radius * std::cos(phase + s / radius), radius * std::sin(phase + s / radius), pitch * s);
    for (int a = 0; a < 3; ++a) p[a] = std::round((p[a] + noise * (2 * uni(rng) - 1)) / grid) * grid;
    if (c.points.empty() || (p - c.points.back()).norm() > 0) c.points.push_back(p);
  }
  return c;
}

TEST(SplineFit, RandomNoisyPolylinesFitWithinToleranceOfEveryPointAndSegment) {
  std::mt19937 rng(20261212);
  int fitted = 0, smooth = 0;
  double worst_ratio = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const Case c = random_case(rng);
    SplineFitOptions o;
    o.tolerance_mm = c.tolerance;
    const std::optional<SplineFit> fit = fit_spline(c.points, o);
    smooth += c.smooth;
    // Where the polyline itself bends more than the tolerance between points no curve may exist.
    if (c.smooth) EXPECT_TRUE(fit) << "trial " << trial << ": " << c.points.size() << " points, tolerance " << c.tolerance;
    if (!fit) continue;
    ++fitted;
    // Sampled every 2 um: the chords' sag is below 1e-6 mm for any curvature under 2 /mm.
    const double measured = test::polyline_distance(fit->curve, c.points, 500.0);
    EXPECT_LE(measured, c.tolerance * (1 + 1e-6) + 1e-6) << "trial " << trial;
    EXPECT_LE(fit->deviation_mm, c.tolerance) << "trial " << trial;
    // What the fit measured itself is what a dense brute force finds, to the sampling.
    EXPECT_NEAR(fit->deviation_mm, measured, 0.05 * c.tolerance) << "trial " << trial;
    EXPECT_LT((fit->curve.point(0.0) - c.points.front()).norm(), 1e-12);
    EXPECT_LT((fit->curve.point(1.0) - c.points.back()).norm(), 1e-12);
    EXPECT_LT(fit->curve.points().size(), c.points.size()) << "trial " << trial;
    worst_ratio = std::max(worst_ratio, measured / c.tolerance);
  }
  EXPECT_GE(smooth, 30);  // the property is tested on many
  std::printf("[ SplineFit ] %d of 60 random polylines fitted (%d smooth); worst deviation %.3f of the tolerance\n",
              fitted, smooth, worst_ratio);
}

TEST(SplineFit, KeepsTheStartTangentItIsGiven) {
  std::vector<Vector3d> points;
  for (int i = 0; i <= 400; ++i) points.emplace_back(20 * std::sin(i * 0.001), 20 - 20 * std::cos(i * 0.001), 0);
  SplineFitOptions o;
  o.start_tangent = Vector3d(1, 1e-4, 0).normalized();  // what a curve before might have ended with
  const std::optional<SplineFit> fit = fit_spline(points, o);
  ASSERT_TRUE(fit);
  const Vector3d t = fit->curve.derivatives(0.0, 1).d1.normalized();
  EXPECT_LT((t - *o.start_tangent).norm(), 1e-12);
  EXPECT_LE(test::polyline_distance(fit->curve, points, 2000.0), o.tolerance_mm * (1 + 1e-6) + 1e-7);
}

TEST(SplineFit, NoiseLargerThanTheToleranceFindsNoCurve) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> noise(-0.02, 0.02);
  std::vector<Vector3d> points;
  for (int i = 0; i <= 500; ++i) points.emplace_back(0.01 * i, noise(rng), 0);
  SplineFitOptions o;
  o.tolerance_mm = 0.001;
  EXPECT_FALSE(fit_spline(points, o));
}

TEST(SplineFit, RefusesTooFewOrRepeatedPoints) {
  EXPECT_THROW(fit_spline(std::vector<Vector3d>{{0, 0, 0}, {1, 0, 0}}, {}), std::invalid_argument);
  EXPECT_THROW(fit_spline(std::vector<Vector3d>{{0, 0, 0}, {1, 0, 0}, {1, 0, 0}}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace nurbsd::planner
