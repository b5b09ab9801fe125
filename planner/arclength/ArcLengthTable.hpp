#pragma once
// Arc length s(u) of a curve (paper eqs. 1-9), tabulated once per curve outside the real-time path.
// Each smooth span (between breakpoints) is cut adaptively into intervals on which the 3-point
// Gauss-Legendre rule agrees with the 5-point rule, and the 5-point rule with itself on the halves, to
// within the tolerance share of the interval; s(u) is then one look-up plus one 3-point quadrature.
// Each interval also carries its largest curvature, so feed limits are known before motion.

#include <cstddef>
#include <limits>
#include <vector>

#include "planner/geometry/Curve.hpp"

namespace nurbsd::planner {

struct ArcLengthInterval {
  double s0 = 0.0;     // arc length at u0, mm
  double s1 = 0.0;     // arc length at u1, mm
  double u0 = 0.0;
  double u1 = 0.0;
  double k_max = 0.0;  // largest curvature on [u0, u1], 1/mm
  int span = 0;        // index of the smooth span (between two breakpoints) it lies in
};

class ArcLengthTable {
 public:
  struct Options {
    double tolerance = 1e-9;  // mm, on the whole curve's length
    double max_interval_length = std::numeric_limits<double>::infinity();  // mm, finer curvature maxima
    int max_depth = 48;       // bisections of one span before giving up
  };

  // Keeps a reference to curve: it must outlive the table. Throws std::invalid_argument for a bad
  // tolerance and std::runtime_error when a span does not converge (e.g. a cusp with C'(u) = 0).
  explicit ArcLengthTable(const Curve& curve) : ArcLengthTable(curve, Options{}) {}
  ArcLengthTable(const Curve& curve, const Options& options);
  ArcLengthTable(const Curve&& curve) = delete;  // would dangle
  ArcLengthTable(const Curve&& curve, const Options& options) = delete;

  const Curve& curve() const { return *curve_; }
  double length() const { return intervals_.back().s1; }
  const std::vector<ArcLengthInterval>& intervals() const { return intervals_; }
  std::size_t span_count() const { return span_count_; }

  // Index of the interval holding u (or s); the ends map to the first and last interval.
  std::size_t interval_at_u(double u) const;
  std::size_t interval_at_s(double s) const;

  // s(u): table plus a 3-point rule from the interval start. Bounded work, no allocation.
  double length_at(double u) const;
  // s(u) with a composite 5-point rule: for the exact solver and for measuring errors, not per cycle.
  double reference_length_at(double u) const;
  // |C'(u)|, the parametric speed ds/du.
  double speed_at(double u) const { return curve_->derivatives(u, 1).d1.norm(); }
  // Largest curvature over the intervals that overlap [s_from, s_to].
  double max_curvature(double s_from, double s_to) const;

 private:
  // g5: the 5-point rule on [a, b], already known to the caller.
  void subdivide(double a, double b, int span, int depth, double tolerance_per_u, double g5);

  const Curve* curve_;
  Options options_;
  std::vector<ArcLengthInterval> intervals_;
  std::size_t span_count_ = 0;
};

}  // namespace nurbsd::planner
