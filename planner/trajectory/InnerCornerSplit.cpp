#include "planner/trajectory/InnerCornerSplit.hpp"

#include <algorithm>
#include <memory>

#include "planner/blending/CornerSplice.hpp"
#include "planner/geometry/InnerCorners.hpp"
#include "planner/geometry/TrimmedCurve.hpp"
#include "planner/orientation/TrimmedOrientation.hpp"

namespace nurbsd::planner {

std::vector<PathItem> split_at_inner_corners(PathItem item) {
  std::vector<PathItem> out;
  std::vector<double> cuts;
  if (item.curve && item.table && !item.joint_move && !item.turn_on_spot) {
    const ArcLengthTable& table = *item.table;
    double s_last = 0.0;
    for (double u : inner_corners(*item.curve)) {
      const double s = table.length_at(u);
      if (s - s_last > CornerSplice::min_piece_mm && table.length() - s > CornerSplice::min_piece_mm) {
        cuts.push_back(u);
        s_last = s;
      }
    }
  }
  if (cuts.empty()) {
    out.push_back(std::move(item));
    return out;
  }
  const std::unique_ptr<const ArcLengthTable> table = std::move(item.table);
  const std::shared_ptr<const Curve> curve(std::move(item.curve));
  const std::shared_ptr<const RotationalInterpolation> orientation(std::move(item.orientation));
  cuts.insert(cuts.begin(), curve->u_begin());
  cuts.push_back(curve->u_end());
  const auto fraction_at = [&](std::size_t k) {
    return k == 0 ? 0.0 : k + 1 == cuts.size() ? 1.0 : std::clamp(table->length_at(cuts[k]) / table->length(), 0.0, 1.0);
  };
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    PathItem piece;
    piece.curve = std::make_unique<const TrimmedCurve>(curve, cuts[k], cuts[k + 1]);
    piece.table = std::make_unique<const ArcLengthTable>(*piece.curve);
    if (orientation) piece.orientation = std::make_unique<const TrimmedOrientation>(orientation, fraction_at(k), fraction_at(k + 1));
    if (item.lines) piece.lines = std::make_unique<const SourceLines>(*item.lines);
    piece.feed_mm_s = item.feed_mm_s;
    piece.rapid = item.rapid;
    piece.exact_stop = item.exact_stop;
    piece.blend_tolerance_mm = item.blend_tolerance_mm;
    piece.max_orientation_speed_rad_s = item.max_orientation_speed_rad_s;
    piece.line = item.line;
    piece.offset_mm = item.offset_mm;
    out.push_back(std::move(piece));
  }
  return out;
}

}  // namespace nurbsd::planner
