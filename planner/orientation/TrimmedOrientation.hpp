#pragma once
// The tool orientation of a TrimmedCurve: the original move's RotationalInterpolation read at the
// original path fraction, so a move whose ends a corner blend cut away keeps the orientation it had
// at every point. The piece covers fractions [f0, f1] of the original; its fraction s maps to
// f0 + s (f1 - f0). The rate is per mm of path, which trimming leaves alone.

#include <memory>

#include "planner/orientation/RotationalInterpolation.hpp"

namespace nurbsd::planner {

class TrimmedOrientation final : public RotationalInterpolation {
 public:
  // Throws std::invalid_argument for a null base or unless 0 <= f0 < f1 <= 1.
  TrimmedOrientation(std::shared_ptr<const RotationalInterpolation> base, double f0, double f1);

  Eigen::Quaterniond orientation(double s, const CurveDerivatives& d) const override {
    return base_->orientation(original(s), d);
  }
  double angular_rate(double s, const CurveDerivatives& d) const override {
    return base_->angular_rate(original(s), d);
  }

 private:
  double original(double s) const { return f0_ + s * (f1_ - f0_); }

  std::shared_ptr<const RotationalInterpolation> base_;
  double f0_;
  double f1_;
};

}  // namespace nurbsd::planner
