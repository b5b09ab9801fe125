#pragma once
// The largest chord error of the setpoints: how far the exact curve between two consecutive
// setpoints strays from the straight chord the drives follow between them. Sampled at 8 points
// per cycle; across a junction, the junction point itself is one of them.

#include <Eigen/Core>
#include <cstddef>

#include "planner/trajectory/PathInterpolator.hpp"

namespace nurbsd::plan {

class ChordErrorMeter {
 public:
  // The next setpoint; returns the chord error of the cycle that ends there.
  double add(const planner::PathSetpoint& setpoint);
  double max_error() const { return max_; }

 private:
  bool have_previous_ = false;
  std::size_t segment_ = 0;
  double u_ = 0.0;
  Eigen::Vector3d point_ = Eigen::Vector3d::Zero();
  double max_ = 0.0;
};

}  // namespace nurbsd::plan
