#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "ExpectThrowWith.hpp"
#include "planner/arclength/ExactParameterSolver.hpp"
#include "planner/arclength/ParameterPredictor.hpp"
#include "planner/geometry/ReferenceCurves.hpp"
#include "planner/lookahead/TrapezoidalProfile.hpp"

namespace nurbsd::planner {
namespace {

struct Errors {
  double u = 0.0;       // max |u - u_exact|
  double length = 0.0;  // max |s(u) - s|, mm
  double largest_correction = 0.0;  // max |s - s(u_predicted)|, mm
  int steps = 0;
};

// Runs the predictor along the whole curve on a rest-to-rest trapezoidal profile sampled every cycle.
Errors run(const Nurbs& curve, double feed, double hz, ParameterPredictor::Options options = {}) {
  const ArcLengthTable table(curve);
  const ExactParameterSolver exact(table);
  ParameterPredictor predictor(table, options);
  TrapezoidalProfile profile;
  if (!TrapezoidalProfile::calculate({table.length(), 0, 0, {feed, 100.0, 0.0}}, profile).ok()) return {};
  Errors e;
  for (double t = 1.0 / hz; t < profile.duration(); t += 1.0 / hz, ++e.steps) {
    const double s = profile.at(t).s;
    const ParameterStep step = predictor.next(s);
    e.u = std::max(e.u, std::abs(step.u - exact.solve(s)));
    e.length = std::max(e.length, std::abs(table.reference_length_at(step.u) - s));
    e.largest_correction = std::max(e.largest_correction, std::abs(step.predicted_length_error));
  }
  return e;
}

struct Case {
  const char* name;
  Nurbs curve;
};

std::vector<Case> curves() {
  return {{"paper circle", yang_red_circle()}, {"cubic", sample_cubic()}, {"rational cubic", sample_rational_cubic()}};
}

// The speed test wants |s(u_k) - s_k| small against the step v T: at 40 mm/s and 1 kHz a length error of
// 1e-9 mm is at most 2e-9 / 0.04 = 5e-8 relative speed error, 20 times inside the 1e-6 asked for.
constexpr double length_bound = 1e-9;

TEST(ParameterPredictor, CubicExtrapolationWithSecondOrderCorrectionTracksTheExactSolver) {
  for (const auto& c : curves()) {
    for (auto [feed, hz] : {std::pair{40.0, 1000.0}, {40.0, 33.3}, {150.0, 75.0}, {250.0, 1000.0}}) {
      const Errors e = run(c.curve, feed, hz);
      std::cout << c.name << " " << feed << " mm/s " << hz << " Hz: " << e.steps << " steps, max |du| " << e.u
                << ", max |ds| " << e.length << " mm, largest correction " << e.largest_correction << " mm\n";
      EXPECT_GT(e.steps, 10);
      EXPECT_LT(e.length, length_bound) << c.name;
      EXPECT_LT(e.u, 1e-11) << c.name;
    }
  }
}

TEST(ParameterPredictor, QuadraticAndFirstOrderVariantsKeepTheSpeedErrorBelow1e6) {
  // Setpoints k-1 and k off by e each change the measured speed by at most 2 e / (v T).
  const double step = 40.0 / 33.3;
  const double speed_bound = 0.5e-6 * step;
  for (const auto& c : curves()) {
    for (int points : {3, 4}) {
      for (auto order : {CorrectionOrder::first, CorrectionOrder::second}) {
        const Errors e = run(c.curve, 40.0, 33.3, {points, order});
        std::cout << c.name << " " << points << "-point, " << (order == CorrectionOrder::first ? "first" : "second")
                  << "-order: max |ds| " << e.length << " mm\n";
        EXPECT_LT(e.length, order == CorrectionOrder::second ? length_bound : speed_bound) << c.name;
      }
    }
  }
}

TEST(ParameterPredictor, CorrectionRemovesMostOfThePredictionError) {
  // Without the table history the first steps rely on the cubic through the table; afterwards the
  // extrapolation predicts; in both cases the correction leaves far less than it found.
  const Errors e = run(sample_rational_cubic(), 250.0, 100.0);
  EXPECT_GT(e.largest_correction, 100 * e.length);
}

TEST(ParameterPredictor, StepBackwardsRestartsCleanly) {
  const Nurbs curve = sample_cubic();
  const ArcLengthTable table(curve);
  const ExactParameterSolver exact(table);
  ParameterPredictor predictor(table);
  for (double s = 1.0; s < 20.0; s += 1.0) predictor.next(s);
  EXPECT_NEAR(predictor.next(5.0).u, exact.solve(5.0), 1e-10);
  EXPECT_EQ(predictor.next(0.0).u, curve.u_begin());
  EXPECT_EQ(predictor.next(table.length() + 1.0).u, curve.u_end());
}

TEST(ParameterPredictor, RejectsOtherExtrapolationOrders) {
  const Nurbs curve = sample_cubic();
  const ArcLengthTable table(curve);
  EXPECT_THROW_WITH(ParameterPredictor(table, {5, CorrectionOrder::first}), std::invalid_argument, "3 or 4");
}

TEST(ExactParameterSolver, InvertsTheCircleToMachinePrecision) {
  const Nurbs circle = yang_red_circle();
  const ArcLengthTable table(circle);
  const ExactParameterSolver exact(table);
  for (double s = 0.0; s < table.length(); s += 7.77) {
    const Eigen::Vector3d p = circle.point(exact.solve(s));
    double angle = std::atan2(p.y(), p.x());
    if (angle < -1e-12) angle += 2 * std::numbers::pi;
    EXPECT_NEAR(200.0 * angle, s, 1e-9);
  }
  EXPECT_EQ(exact.solve(-1.0), 0.0);
  EXPECT_EQ(exact.solve(1e6), 1.0);
}

}  // namespace
}  // namespace nurbsd::planner
