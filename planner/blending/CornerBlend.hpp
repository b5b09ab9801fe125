#pragma once
// G64 P tol: replaces a corner between two curves by a quintic Bezier that is G2 (same point, tangent and
// curvature vector) with both neighbours at the cut points, within tol of the programmed corner.
//
// Construction: both curves are cut at the same arc length L from the corner. With P0, T0, K0 the point,
// unit tangent and curvature vector at the first cut and P5, T5, K5 at the second, and a = 5 (1 - q1) L,
//   Q0 = P0, Q1 = P0 + (1 - q1) L T0, Q2 = P0 + (1 - q2) L T0 + a^2/20 K0,
//   Q5 = P5, Q4 = P5 - (1 - q1) L T5, Q3 = P5 - (1 - q2) L T5 + a^2/20 K5,
// so B'(0) = a T0 and the normal part of B''(0) is a^2 K0 (G2), and alike at the end. Between two lines
// the control points lie on the legs at L, q1 L and q2 L from the corner, the blend is symmetric and its
// midpoint, the point nearest the corner, lies (1 + 5 q1 + 10 q2)/16 L sin(theta/2) from it (theta the
// turning angle): L follows from tol in closed form. Otherwise L is found by a bounded bracketed search on
// the measured deviation, which is close to linear in L. A quintic rather than two cubics or clothoids:
// one polynomial piece, G2 by construction from the neighbours' own derivatives (lines, arcs, NURBS
// alike), exact as a planner::Nurbs, and with a closed form for the common case.
// q1, q2 (leg_spacing) come from a table over the turning angle, found offline by minimising the blend's
// peak curvature for a given deviation (a grid over q1, q2 at every 15 deg); interpolated, they stay within
// 0.5 % of that optimum up to 165 deg, and the peak curvature is 35-70 % below a fixed spacing
// (q1 = 0.8, q2 = 0.4) below 60 deg and above 120 deg, so the blend is passed faster.

#include <numbers>

#include "planner/arclength/ArcLengthTable.hpp"
#include "planner/blending/CornerBlendResult.hpp"

namespace nurbsd::planner {

class CornerBlend {
 public:
  struct Options {
    double tolerance = 0.0;                // P, mm, > 0
    double max_trim_fraction = 0.5;        // of each neighbour's programmed length, in (0, 0.5]
    double tangent_angle = 1e-7;           // rad: below this the join is tangent
    double reversal_angle = std::numbers::pi * 175.0 / 180.0;  // rad: from this on the corner is a stop
    double join_tolerance = 1e-6;          // mm: the curves must meet within this
    int samples = 32;                      // per piece, for the measured deviation and curvature
    int max_iterations = 40;               // of the search for L on curved neighbours
  };

  // Throws std::invalid_argument for options out of range.
  explicit CornerBlend(const Options& options);

  // from, to: the tables of the programmed (untrimmed) curves, `from` ending where `to` begins. Cuts are
  // bounded by max_trim_fraction of these lengths, so with <= 0.5 the blends at the two ends of one
  // curve never overlap; at 0.5 they can meet, and the piece left between them (u_b of one corner to u_a
  // of the next, shorter than ~1e-9 mm) is then dropped from the path rather than trimmed to nothing.
  // Throws std::invalid_argument when the curves do not meet.
  CornerBlendResult calculate(const ArcLengthTable& from, const ArcLengthTable& to) const;

  const Options& options() const { return options_; }

  // Where a line-line blend puts its inner control points, as fractions of L from the corner.
  struct LegSpacing {
    double q1 = 0.0;
    double q2 = 0.0;
  };
  static LegSpacing leg_spacing(double angle);

 private:
  Options options_;
};

}  // namespace nurbsd::planner
