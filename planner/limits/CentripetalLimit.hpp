#pragma once
// Centripetal acceleration bound on curved path: v^2 k <= A, so v <= sqrt(A/k).

namespace nurbsd::planner {

class CentripetalLimit {
 public:
  explicit CentripetalLimit(double max_accel_mm_s2);  // throws std::invalid_argument unless > 0

  double max_speed(double k) const;      // sqrt(A/k), infinite for k <= 0
  double max_curvature(double v) const;  // A/v^2, infinite for v <= 0

 private:
  double max_accel_;
};

}  // namespace nurbsd::planner
