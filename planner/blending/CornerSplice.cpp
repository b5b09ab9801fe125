#include "planner/blending/CornerSplice.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <stdexcept>

#include "planner/orientation/FixedOrientation.hpp"
#include "planner/limits/JunctionSpeedLimit.hpp"
#include "planner/geometry/QuinticBezier.hpp"
#include "planner/orientation/ScrewOrientation.hpp"
#include "planner/geometry/TrimmedCurve.hpp"
#include "planner/orientation/TrimmedOrientation.hpp"

namespace nurbsd::planner {

namespace {

constexpr double no_limit = std::numeric_limits<double>::infinity();
constexpr double blend_intervals = 16.0;
constexpr double limit_intervals = 4.0;

// The move's path fraction at u, on its programmed length.
double fraction_at(const ArcLengthTable& table, double u) {
  return std::clamp(table.length_at(u) / table.length(), 0.0, 1.0);
}

}  // namespace

void CornerSplice::add(PathItem& item, std::vector<SplicedSegment>& out) {
  if (!item.curve || !item.table) throw std::invalid_argument("CornerSplice: a move needs its curve and arc-length table");
  Move next;
  next.curve = std::move(item.curve);
  next.table = std::move(item.table);
  next.orientation = std::move(item.orientation);
  next.joint_move = std::move(item.joint_move);
  next.turn_on_spot = item.turn_on_spot;
  next.lines = std::move(item.lines);
  next.u_begin = next.curve->u_begin();
  next.feed_mm_s = item.rapid || next.joint_move || next.turn_on_spot ? limits_.max_feed_mm_s : item.feed_mm_s;
  next.max_orientation_speed_rad_s = item.max_orientation_speed_rad_s;
  next.exact_stop = item.exact_stop || next.joint_move || next.turn_on_spot;
  next.blend_tolerance_mm = next.exact_stop ? 0.0 : item.blend_tolerance_mm;
  next.line = item.line;
  next.offset_mm = item.offset_mm;
  if (last_) join(*last_, next, out);
  last_ = std::move(next);
}

void CornerSplice::stop(std::vector<SplicedSegment>& out) {
  if (!last_) return;
  std::optional<SplicedSegment> rest = piece(*last_, last_->curve->u_end(), false);
  rest->junction_v_max = 0.0;
  out.push_back(std::move(*rest));
  last_.reset();
}

void CornerSplice::join(Move& from, Move& to, std::vector<SplicedSegment>& out) {
  const double u_end = from.curve->u_end();
  std::optional<CornerBlendResult> corner;
  if (from.blend_tolerance_mm > 0.0 && !to.joint_move && !to.turn_on_spot) {
    const CornerBlend& blender = corner_blend(from.blend_tolerance_mm);
    // Moves that do not meet (no blend can join them) are joined as before.
    const double gap = (from.curve->point(u_end) - to.curve->point(to.curve->u_begin())).norm();
    if (gap <= blender.options().join_tolerance) corner = blender.calculate(*from.table, *to.table);
  }
  if (corner && corner->kind == CornerKind::blended) {
    // Between two blends the piece may be ~0 long: the blends then meet G2 without it.
    if (std::optional<SplicedSegment> before = piece(from, corner->u_a, true)) {
      before->junction_v_max = no_limit;
      out.push_back(std::move(*before));
    }
    out.push_back(blend(from, to, *corner));
    to.u_begin = corner->u_b;
    ++blends_;
    return;
  }
  // A piece that reaches the move's end is never shorter than half of it (CornerBlend's trim bound): kept.
  std::optional<SplicedSegment> whole = piece(from, u_end, false);
  const bool stop = from.exact_stop || to.joint_move || to.turn_on_spot || (corner && corner->kind == CornerKind::stop);
  whole->junction_v_max = stop ? 0.0 : junction_speed_limit(*whole->segment.table, *to.table, limits_);
  out.push_back(std::move(*whole));
}

std::optional<SplicedSegment> CornerSplice::piece(const Move& m, double u_end, bool may_drop) const {
  SplicedSegment out;
  PlannedSegment& s = out.segment;
  if (m.u_begin == m.curve->u_begin() && u_end == m.curve->u_end()) {
    s.curve = m.curve;
    s.table = m.table;
    s.orientation = m.orientation;
    s.joint_move = m.joint_move;
    s.turn_on_spot = m.turn_on_spot;
  } else {
    const double f0 = fraction_at(*m.table, m.u_begin);
    const double f1 = fraction_at(*m.table, u_end);
    if (may_drop && !((f1 - f0) * m.table->length() > min_piece_mm)) return std::nullopt;
    auto trimmed = std::make_shared<const TrimmedCurve>(m.curve, m.u_begin, u_end);
    s.table = std::make_shared<const ArcLengthTable>(*trimmed);
    s.curve = std::move(trimmed);
    if (m.orientation) s.orientation = std::make_shared<const TrimmedOrientation>(m.orientation, f0, f1);
  }
  s.predictor = std::make_unique<ParameterPredictor>(*s.table);
  s.lines = m.lines;  // a trimmed curve keeps its base's parameter
  s.line = m.line;
  s.offset_mm = m.offset_mm;
  out.feed_mm_s = m.feed_mm_s;
  out.max_orientation_speed_rad_s = m.max_orientation_speed_rad_s;
  return out;
}

SplicedSegment CornerSplice::blend(const Move& from, const Move& to, CornerBlendResult& corner) const {
  SplicedSegment out;
  PlannedSegment& s = out.segment;
  // The same quintic in the power basis: evaluated per table node and per cycle at a fraction of
  // the general NURBS evaluation's cost.
  const std::vector<Eigen::Vector3d>& q = corner.blend->points();
  auto curve = std::make_shared<const QuinticBezier>(std::array<Eigen::Vector3d, 6>{q[0], q[1], q[2], q[3], q[4], q[5]});
  // A short blend's length converges in one interval, but its parametric speed is far from even: the
  // predictor's first steps, interpolated from the table's nodes, then missed by up to 7e-4 mm on a
  // 0.01 mm blend. Nodes every 1/16 of it (it is no longer than the legs it replaces) hold them to
  // the table's accuracy, and keep the curvature maxima, so the speed limits, local.
  ArcLengthTable::Options fine, coarse;
  coarse.max_interval_length = (corner.trim_a + corner.trim_b) / limit_intervals;
  fine.max_interval_length = (corner.trim_a + corner.trim_b) / blend_intervals;
  s.table = std::make_shared<const ArcLengthTable>(*curve, fine);
  out.limits_table = std::make_shared<const ArcLengthTable>(*curve, coarse);
  s.curve = std::move(curve);
  s.predictor = std::make_unique<ParameterPredictor>(*s.table);
  const auto orientation_at = [](const Move& m, double u) {
    return m.orientation->orientation(fraction_at(*m.table, u), m.curve->derivatives(u, 3));
  };
  if (from.orientation && to.orientation)
    s.orientation = std::make_shared<const ScrewOrientation>(orientation_at(from, corner.u_a),
                                                             orientation_at(to, corner.u_b), s.length());
  else if (from.orientation)
    s.orientation = std::make_shared<const FixedOrientation>(orientation_at(from, corner.u_a));
  else if (to.orientation)
    s.orientation = std::make_shared<const FixedOrientation>(orientation_at(to, corner.u_b));
  s.line = from.line;
  s.offset_mm = from.offset_mm;
  // Neither block's feed is exceeded in the corner that joins them.
  out.feed_mm_s = std::min(from.feed_mm_s, to.feed_mm_s);
  out.max_orientation_speed_rad_s = std::min(from.max_orientation_speed_rad_s, to.max_orientation_speed_rad_s);
  out.junction_v_max = no_limit;
  return out;
}

const CornerBlend& CornerSplice::corner_blend(double tolerance_mm) {
  if (!corner_blend_ || corner_blend_->options().tolerance != tolerance_mm) {
    CornerBlend::Options o;
    o.tolerance = tolerance_mm;
    corner_blend_.emplace(o);
  }
  return *corner_blend_;
}

}  // namespace nurbsd::planner
