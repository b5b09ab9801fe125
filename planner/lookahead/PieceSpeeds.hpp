#pragma once
// How the lookahead compares a piece's speeds with the limits it spans: with a relative slack for
// rounding, and knowing where along the piece its peak speed lies.

#include <algorithm>
#include <utility>

#include "planner/lookahead/SCurveProfile.hpp"

namespace nurbsd::planner::lookahead_detail {

constexpr double speed_tol = 1e-9;  // relative slack for rounding in speed comparisons

inline bool exceeds(double v, double cap) { return v > cap * (1.0 + speed_tol) + 1e-12; }

// Path lengths (from the piece start) where the piece is at its peak speed: the cruise, or the
// single point between ramp up and ramp down. The peak is always at a phase boundary.
inline std::pair<double, double> peak_range(const SCurveProfile& p) {
  const double peak = p.peak_speed();
  double first = -1.0, last = 0.0;
  auto visit = [&](const PathState& x) {
    if (x.v >= peak * (1.0 - 1e-15)) {
      if (first < 0.0) first = x.s;
      last = x.s;
    }
  };
  for (int i = 0; i < p.phase_count(); ++i) visit(p.phase(i).start);
  visit(p.end_state());
  return {std::max(first, 0.0), last};
}

}  // namespace nurbsd::planner::lookahead_detail
