#pragma once
// How fast the path may pass a point where one coordinate's path (a machine axis, or a joint's q(s))
// has a kink: its rate dq/ds steps by `step` there. The setpoints see it as a velocity jump of
// step * v within one cycle. With v_hi = v + A T the fastest the path moves in the cycles around the
// point (A the path acceleration, T the cycle), the sampled differences are at most
//   second / T^2:  step v_hi / T   + curvature v_hi^2 + rate A      (<= max_accel)
//   third  / T^3:  step v_hi / T^2 + 3 curvature v_hi A + rate J     (<= max_jerk, J the path jerk)
// where rate and curvature bound |dq/ds| and |d2q/ds2| on both sides (the smooth motion's own
// share). The first term is the step, spread over at most one cycle's travel; the others are what
// the smooth motion adds to the same difference. The derivative of the curvature (q''') is left out:
// it adds v^3 q''' T^0 to the third difference, second order next to the step's term at the speeds
// a kink allows.
//
// One third difference spans three cycles of travel, 3 v_hi T. Each kink inside that span adds up to
// step v_hi / T^2 to it, with the sign of where it falls: kinks do not average out (a chain of 0.1 mm
// CAM chords around a 20 mm circle, sampled at 1 kHz near 150 mm/s, broke the axes' jerk 22-fold).
// So where the next kink may lie closer than that span (`spacing`, the shorter of the two pieces of
// path that meet here), each kink keeps to a share spacing / (6 v_hi T) of the jerk budget: the kinks
// of any one span then share at most all of it (the shorter pieces beside the kinks of a span add up
// to at most twice its length), and a kink with no other within its span keeps all of it.

#include <limits>

namespace nurbsd::planner {

struct KinkPath {
  double cycle_s = 1e-3;  // T
  double accel = 0.0;     // path acceleration limit A, mm/s^2
  double jerk = 0.0;      // path jerk limit J, mm/s^3
};

struct CoordinateKink {
  double step = 0.0;       // |dq/ds| jump, per mm
  double rate = 0.0;       // max |dq/ds| on both sides, per mm
  double curvature = 0.0;  // max |d2q/ds2| on both sides, per mm^2
  double spacing = std::numeric_limits<double>::infinity();  // mm to the nearest other kink, at least
};

// Largest path speed (mm/s, >= 0; +inf for no step) at which the kink keeps the coordinate within
// max_accel and max_jerk (either may be +inf) by its sampled differences.
double kink_speed_limit(const CoordinateKink& kink, double max_accel, double max_jerk, const KinkPath& path);

}  // namespace nurbsd::planner
