#pragma once
// G64 P / KRL C_DIS on the planning side: the moves of a path, in order, turned into the segments the
// lookahead plans, each with its junction into the next. A corner between two moves whose first
// allows a blend (blend_tolerance_mm > 0, no exact stop) goes to CornerBlend with the two programmed,
// untrimmed curves:
//  - tangent: the moves join as they are, at junction_speed_limit (no limit for a true tangent);
//  - stop (a reversal, or no blend within the tolerance): the first move ends at rest;
//  - blended: the first move ends at u_a (a TrimmedCurve of it, from where its previous corner's
//    blend left it), the blend follows as its own segment and the next move starts at u_b. Both
//    joins are G2 (point, tangent and curvature agree), so they carry no junction limit of their
//    own: the speed limits of the curves on either side bound the motion through them.
// A trimmed piece keeps its move's orientation as a function of the move's own path fraction
// (TrimmedOrientation); the blend turns the shortest way from the orientation where it starts to
// the one where it ends, by fraction (ScrewOrientation). The blend reports the first move's source
// line: it is that block's G64 P (or C_DIS) that rounds the corner. A piece left shorter than
// min_piece_mm between two blends is dropped: its blends meet G2 without it.
//
// Arc-length tables of the pieces and blends are built here, on the planning side; an untrimmed
// move keeps the table it came with.

#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "planner/arclength/ArcLengthTable.hpp"
#include "planner/blending/CornerBlend.hpp"
#include "planner/geometry/Curve.hpp"
#include "planner/limits/MotionLimits.hpp"
#include "planner/trajectory/PathSource.hpp"
#include "planner/trajectory/PlannedSegment.hpp"
#include "planner/orientation/RotationalInterpolation.hpp"

namespace nurbsd::planner {

// One segment ready for the lookahead (s_begin and index are the planner's to set).
struct SplicedSegment {
  PlannedSegment segment;
  double feed_mm_s = 0.0;       // programmed feed; the machine's rapid speed for G0
  double junction_v_max = 0.0;  // into the segment after it, mm/s (+inf: no limit of its own)
  // What its speed limits are taken over: a coarser table of the same curve for a blend (its own
  // table's nodes serve the parameter predictor); null: segment.table.
  std::shared_ptr<const ArcLengthTable> limits_table;
  // The program's orientation speed limit ($VEL.ORI1) of its move; a blend keeps the smaller of two.
  double max_orientation_speed_rad_s = std::numeric_limits<double>::infinity();
};

class CornerSplice {
 public:
  static constexpr double min_piece_mm = 1e-6;

  // limits: for the rapid speed and the junction limits of unblended corners.
  explicit CornerSplice(const MotionLimits& limits) : limits_(limits) {}

  // The next move (item.curve and item.table set; throws std::invalid_argument otherwise). Appends to
  // out, in path order, what can be planned now: all before this move but its previous one's end.
  void add(PathItem& item, std::vector<SplicedSegment>& out);
  // The path comes to rest after the last move (a stop, a dwell, the program's end): that move goes
  // out, ending at rest.
  void stop(std::vector<SplicedSegment>& out);
  // Forgets the last move (an abort: the path beyond the stop is gone).
  void clear() { last_.reset(); }
  // A move waits for the next to know how its end is joined.
  bool waiting() const { return last_.has_value(); }
  // Corners replaced by a blend so far.
  std::size_t blends() const { return blends_; }

 private:
  struct Move {
    std::shared_ptr<const Curve> curve;  // as programmed
    std::shared_ptr<const ArcLengthTable> table;
    std::shared_ptr<const RotationalInterpolation> orientation;
    std::shared_ptr<const JointMove> joint_move;  // a joint move is never blended: it starts and ends at rest
    bool turn_on_spot = false;  // nor is a turn on the spot
    std::shared_ptr<const SourceLines> lines;
    double u_begin = 0.0;  // where the previous corner's blend left it
    double feed_mm_s = 0.0;
    double max_orientation_speed_rad_s = 0.0;
    double blend_tolerance_mm = 0.0;  // 0: no blend at its end
    bool exact_stop = false;
    int line = 0;
    Eigen::Vector3d offset_mm = Eigen::Vector3d::Zero();
  };

  void join(Move& from, Move& to, std::vector<SplicedSegment>& out);
  // m.u_begin to u_end of the move; empty when may_drop and shorter than min_piece_mm.
  std::optional<SplicedSegment> piece(const Move& m, double u_end, bool may_drop) const;
  SplicedSegment blend(const Move& from, const Move& to, CornerBlendResult& corner) const;
  const CornerBlend& corner_blend(double tolerance_mm);

  MotionLimits limits_;
  std::optional<Move> last_;
  std::optional<CornerBlend> corner_blend_;  // for the last tolerance seen
  std::size_t blends_ = 0;
};

}  // namespace nurbsd::planner
