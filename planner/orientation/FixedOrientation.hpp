#pragma once
// FIXED_ORIENT (KRL #CONSTANT): the start orientation throughout; the target's is not reached.

#include "planner/orientation/RotationalInterpolation.hpp"

namespace nurbsd::planner {

class FixedOrientation final : public RotationalInterpolation {
 public:
  explicit FixedOrientation(const Eigen::Quaterniond& start) : start_(start.normalized()) {}

  Eigen::Quaterniond orientation(double, const CurveDerivatives&) const override { return start_; }
  double angular_rate(double, const CurveDerivatives&) const override { return 0.0; }

 private:
  Eigen::Quaterniond start_;
};

}  // namespace nurbsd::planner
