#pragma once
// What CornerBlend says about one corner: pass it as it is (tangent join), stop at it (reversal), or
// replace it by a blend curve spliced between u_a on the first curve and u_b on the second.

#include <optional>

#include "planner/geometry/Nurbs.hpp"

namespace nurbsd::planner {

enum class CornerKind {
  tangent,  // the tangents agree: no blend, no slowing for the corner
  blended,  // `blend` replaces the first curve after u_a and the second before u_b
  stop,     // a reversal (or no blend within tolerance): come to rest at the corner
};

struct CornerBlendResult {
  CornerKind kind = CornerKind::tangent;
  double angle = 0.0;  // rad, between the end tangent of the first curve and the start tangent of the second
  double u_a = 0.0;    // first curve ends here (its u_end unless blended)
  double u_b = 0.0;    // second curve starts here (its u_begin unless blended)
  double trim_a = 0.0; // mm of the first curve replaced (arc length from u_a to its end)
  double trim_b = 0.0; // mm of the second curve replaced
  std::optional<Nurbs> blend;  // quintic Bezier, u in [0, 1]; only when blended
  double deviation = 0.0;      // mm, measured Hausdorff distance between blend and the replaced corner
  double max_curvature = 0.0;  // 1/mm, largest curvature on the blend (measured)
};

}  // namespace nurbsd::planner
