#pragma once
// The paper's chord theorem (eqs. 26-27): in one cycle T the path advances L = v T; on a piece of curve
// of curvature at most k the chord stays within tolerance d of the curve when L <= pi/k and
// L <= 2 sqrt(d (2/k - d)). Hence the speed limit v_chord(k) and, inverted, the largest curvature a
// given speed may pass.

#include <limits>

namespace nurbsd::planner {

class ChordErrorLimit {
 public:
  // Throws std::invalid_argument unless cycle_s > 0 and tolerance_mm > 0 (both finite).
  ChordErrorLimit(double cycle_s, double tolerance_mm);

  double cycle() const { return cycle_; }
  double tolerance() const { return tolerance_; }

  // Largest speed (mm/s) with chord error <= d on curvature k (1/mm); infinite for k <= 0.
  double max_speed(double k) const;
  // Largest curvature (1/mm) that speed v (mm/s) passes within d; infinite for v <= 0.
  double max_curvature(double v) const;

 private:
  double cycle_;
  double tolerance_;
};

}  // namespace nurbsd::planner
