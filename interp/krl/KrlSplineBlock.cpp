#include "interp/krl/KrlSplineBlock.hpp"

#include <fmt/format.h>

#include "interp/krl/KrlMotionSyntax.hpp"

namespace nurbsd::interp::krl {

using Kind = KrlToken::Kind;

KrlSplineBlock KrlSplineBlock::open(KrlTokenCursor& c) {
  const KrlToken& head = c.take("SPLINE");
  c.expect_end("SPLINE");
  return KrlSplineBlock(c.location(head));
}

bool KrlSplineBlock::read(KrlTokenCursor& c, const KrlValueReader& values, const RobotModal& modal,
                          KrlTargets& targets) {
  const KrlToken& head = c.take("a spline statement");
  if (head.kind == Kind::name && head.text == "ENDSPLINE") {
    approximated_ = take_approximation(c);
    c.expect_end("ENDSPLINE");
    if (move_.points.empty()) c.fail(head, "SPLINE without points");
    return true;
  }
  SplinePoint p;
  p.source = c.location(head);
  if (head.text == "SPL") {
    p.kind = SplineSegmentKind::spl;
  } else if (head.text == "SLIN") {
    p.kind = SplineSegmentKind::slin;
  } else if (head.text == "SCIRC") {
    p.kind = SplineSegmentKind::scirc;
  } else {
    c.fail(head, fmt::format("only SPL, SLIN, SCIRC and system variable assignments may stand in a SPLINE, found '{}'",
                             head.text));
  }
  require_path_settings(c, head, "SPLINE", true, modal, targets);
  if (p.kind == SplineSegmentKind::scirc) {
    p.aux = targets.read_auxiliary(c, values, "the auxiliary point");
    c.expect_punct(',', "',' and the target");
  }
  p.target = targets.read_cartesian(c, values, "a Cartesian target");
  if (p.kind == SplineSegmentKind::scirc) p.angle_deg = take_circular_angle(c);
  c.expect_end("the spline point");
  move_.points.push_back(std::move(p));
  return false;
}

}  // namespace nurbsd::interp::krl
