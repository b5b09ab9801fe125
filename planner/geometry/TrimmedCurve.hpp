#pragma once
// A curve restricted to [u0, u1] of another curve, in the other curve's own parametrisation: what is
// left of a programmed block after corner blends have cut its ends, or a piece of a curve between the
// corners inside it (InnerCornerSplit). Shares the base curve, copies none of its geometry. Where u1 is
// a breakpoint of the base, the end is the piece before it: the base's derivatives one ulp below u1 (a
// NURBS evaluates the span that begins at a knot at the knot itself, and at a corner its tangent is the
// next piece's).

#include <memory>

#include "planner/geometry/Curve.hpp"

namespace nurbsd::planner {

class TrimmedCurve final : public Curve {
 public:
  // Throws std::invalid_argument for a null base, non-finite bounds, bounds outside the base's range or
  // u0 >= u1. A base that is itself a TrimmedCurve is unwrapped, so trims never nest.
  TrimmedCurve(std::shared_ptr<const Curve> base, double u0, double u1);

  double u_begin() const override { return u0_; }
  double u_end() const override { return u1_; }
  CurveDerivatives derivatives(double u, int order = 3) const override;
  std::vector<double> breakpoints() const override;  // the base's inside (u0, u1), and u0, u1

  const std::shared_ptr<const Curve>& base() const { return base_; }

 private:
  std::shared_ptr<const Curve> base_;
  double u0_;
  double u1_;
  double u1_inside_;  // where u1 is evaluated: u1, or one ulp below it at a breakpoint of the base
};

}  // namespace nurbsd::planner
