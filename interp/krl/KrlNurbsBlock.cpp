#include "interp/krl/KrlNurbsBlock.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "interp/krl/KrlMotionSyntax.hpp"
#include "planner/geometry/Nurbs.hpp"

namespace nurbsd::interp::krl {

namespace {
using Kind = KrlToken::Kind;
constexpr double same_point_mm = 1e-4;  // "the first control point is the current position"
}  // namespace

KrlNurbsBlock::KrlNurbsBlock(SourceLocation at, int degree) : at_(std::move(at)) { move_.degree = degree; }

KrlNurbsBlock KrlNurbsBlock::open(KrlTokenCursor& c) {
  const KrlToken& head = c.take("NURBS");
  const KrlToken& kw = c.take("DEGREE");
  if (kw.kind != Kind::name || kw.text != "DEGREE") c.fail(kw, "expected DEGREE n after NURBS");
  const KrlToken& at = c.upcoming();
  const double degree = c.number("the degree");
  if (degree != std::floor(degree) || degree < 1 || degree > planner::Nurbs::max_degree)
    c.fail(at, fmt::format("the NURBS degree must be an integer in 1..{}", planner::Nurbs::max_degree));
  c.expect_end("NURBS DEGREE n");
  return KrlNurbsBlock(c.location(head), static_cast<int>(degree));
}

bool KrlNurbsBlock::read(KrlTokenCursor& c, const KrlValueReader& values, const RobotModal& modal,
                         KrlTargets& targets) {
  const KrlToken& head = c.take("a NURBS statement");
  if (head.kind == Kind::name && head.text == "ENDNURBS") {
    approximated_ = take_approximation(c);
    c.expect_end("ENDNURBS");
    try {
      planner::Nurbs check(move_.degree, move_.control_points, move_.weights, move_.knots);
    } catch (const std::invalid_argument& e) {
      c.fail(head, e.what());
    }
    return true;
  }
  if (head.kind == Kind::name && head.text == "NCP") {
    control_pose(c, head, values, modal, targets);
    return false;
  }
  if (head.kind == Kind::name && head.text == "KNOTS") {
    do {
      move_.knots.push_back(c.number("a knot"));
    } while (c.take_punct(','));
    c.expect_end("the knots");
    has_knots_ = true;
    return false;
  }
  c.fail(head, fmt::format("only NCP, KNOTS and ENDNURBS may stand in a NURBS block, found '{}'", head.text));
}

void KrlNurbsBlock::control_pose(KrlTokenCursor& c, const KrlToken& head, const KrlValueReader& values,
                                 const RobotModal& modal, KrlTargets& targets) {
  if (has_knots_) c.fail(head, "NCP after KNOTS: give every control pose first");
  require_path_settings(c, head, "NURBS", true, modal, targets);
  const KrlToken& at = c.upcoming();
  KrlValue v = values.read(c, KrlValue::Type::frame, "a control pose {X, Y, Z [, A, B, C]}");
  if (!v.values[0] || !v.values[1] || !v.values[2]) c.fail(at, "a control pose needs X, Y and Z");
  const bool has_abc = v.values[3] || v.values[4] || v.values[5];
  if (has_abc && !(v.values[3] && v.values[4] && v.values[5])) c.fail(at, "a control pose gives all of A B C or none");
  if (move_.target_orientation) c.fail(head, "only the last control pose may give A B C");
  const Eigen::Vector3d p(*v.values[0], *v.values[1], *v.values[2]);
  if (move_.control_points.empty()) {
    const KrlValue& here_v = *targets.cartesian();
    const Eigen::Vector3d here(*here_v.values[0], *here_v.values[1], *here_v.values[2]);
    if ((p - here).norm() > same_point_mm)
      c.fail(at, fmt::format("the first control point must be the current position X{:.4f} Y{:.4f} Z{:.4f}",
                             here.x(), here.y(), here.z()));
  }
  double w = 1.0;
  if (const KrlToken* t = c.peek(); t && t->kind == Kind::name && t->text == "W") {
    c.skip();
    const KrlToken& wat = c.upcoming();
    w = c.number("the weight");
    if (!(w > 0) || !std::isfinite(w)) c.fail(wat, "a NURBS weight must be > 0");
  }
  c.expect_end("the control pose");
  move_.control_points.push_back(p);
  move_.weights.push_back(w);
  // The curve ends on its last control point (clamped knots): that is the next motion's start.
  targets.end_at(v, has_abc);
  if (has_abc) move_.target_orientation = Eigen::Quaterniond(frame_of(v).linear());
}

}  // namespace nurbsd::interp::krl
