#include "planner/trajectory/PathInterpolator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace nurbsd::planner {

PathInterpolator::PathInterpolator(double cycle_s, const Eigen::Vector3d& start_machine) : cycle_(cycle_s) {
  if (!(cycle_s > 0.0) || !std::isfinite(cycle_s)) throw std::invalid_argument("interpolator cycle must be > 0 s");
  last_.machine = start_machine;
  last_.program = start_machine;
}

bool PathInterpolator::step(const std::deque<PlannedSegment>& segments, const SpeedPlan& pieces, bool complete,
                            PathSetpoint& out) {
  const double t = t_ + cycle_;
  std::size_t p = piece_;
  while (p < pieces.size() && pieces[p].t_end() < t) ++p;
  PathState x;
  if (p == pieces.size()) {
    if (!complete) return false;
    x = p > 0 ? pieces[p - 1].at(t) : last_.path;
    x.v = x.a = x.j = 0.0;
  } else if (t < pieces[p].t0) {  // at rest between pieces: a dwell
    x.s = pieces[p].s0;
  } else {
    x = pieces[p].at(t);
  }
  // At the end of the program keep a piece behind, so the final state stays known.
  piece_ = p == pieces.size() && p > 0 ? p - 1 : p;
  t_ = t;
  out.t = t;
  out.path = x;
  out.last = complete && p == pieces.size();
  if (segments.empty()) {
    out.machine = last_.machine;
    out.program = last_.program;
    out.line = last_.line;
    out.curve = nullptr;
    out.joint_move = nullptr;
  } else {
    std::size_t g = segment_;
    while (g + 1 < segments.size() && x.s >= segments[g + 1].s_begin) ++g;
    segment_ = g;
    const PlannedSegment& seg = segments[g];
    const double local = std::clamp(x.s - seg.s_begin, 0.0, seg.length());
    const double u = local >= seg.length() ? seg.curve->u_end() : seg.predictor->next(local).u;
    out.segment = seg.index;
    out.feed_mm_s = seg.feed_mm_s;
    out.curve = seg.curve.get();
    out.u = u;
    const double fraction = local / seg.length();
    out.fraction = fraction;
    out.joint_move = seg.joint_move.get();
    if (seg.orientation) {
      const CurveDerivatives d = seg.curve->derivatives(u);
      out.machine = d.point;
      out.orientation = seg.orientation->orientation(fraction, d);
      out.angular_speed_rad_s = seg.orientation->angular_rate(fraction, d) * x.v;
    } else {
      out.machine = seg.curve->point(u);
      out.orientation.reset();
      out.angular_speed_rad_s = 0.0;
    }
    out.program = out.machine - seg.offset_mm;
    out.line = seg.lines ? seg.lines->at(u) : seg.line;
  }
  last_ = out;
  return true;
}

void PathInterpolator::forget(std::size_t segments, std::size_t pieces) {
  segment_ -= std::min(segment_, segments);
  piece_ -= std::min(piece_, pieces);
}

}  // namespace nurbsd::planner
