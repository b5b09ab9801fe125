#pragma once
// What the lookahead hands on: consecutive S-curve pieces placed on the path and on the clock.
// Each piece starts and ends at zero acceleration, and one ends where and when the next starts,
// with the same speed.

#include <algorithm>
#include <deque>

#include "planner/lookahead/SCurveProfile.hpp"

namespace nurbsd::planner {

struct PlannedPiece {
  double t0 = 0.0;  // s, on the planner's clock
  double s0 = 0.0;  // mm, path length at the start of the piece
  SCurveProfile profile;

  double t_end() const { return t0 + profile.duration(); }
  double s_end() const { return s0 + profile.length(); }
  // State at plan time t, with s as path length from the start of the path.
  PathState at(double t) const {
    PathState x = profile.at(t - t0);
    x.s += s0;
    return x;
  }
};

using SpeedPlan = std::deque<PlannedPiece>;

// The plan's state at time t; before the first piece its start, after the last its end.
inline PathState state_at(const SpeedPlan& plan, double t) {
  if (plan.empty()) return {};
  auto it = std::upper_bound(plan.begin(), plan.end(), t, [](double x, const PlannedPiece& p) { return x < p.t0; });
  if (it != plan.begin()) --it;
  return it->at(t);
}

}  // namespace nurbsd::planner
