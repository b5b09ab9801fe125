#include "interp/krl/KrlMotionSyntax.hpp"

#include <fmt/format.h>

#include <cmath>

namespace nurbsd::interp::krl {

namespace {
using Kind = KrlToken::Kind;
constexpr double max_circular_angle_deg = 3600.0;  // ten turns
}  // namespace

void require_path_settings(const KrlTokenCursor& c, const KrlToken& head, const char* motion, bool needs_position,
                           const RobotModal& modal, const KrlTargets& targets) {
  if (!modal.vel_cp_mm_s) c.fail(head, fmt::format("{} needs $VEL.CP (set it before the first path motion)", motion));
  if (needs_position && !targets.cartesian())
    c.fail(head, fmt::format("{} needs a Cartesian position before it (a Cartesian PTP or LIN)", motion));
}

bool take_approximation(KrlTokenCursor& c) {
  const KrlToken* t = c.peek();
  if (!t) return false;
  if (t->kind == Kind::name && t->text == "C_DIS") {
    c.skip();
    return true;
  }
  if (t->kind == Kind::name && (t->text == "C_PTP" || t->text == "C_VEL" || t->text == "C_ORI" || t->text == "C_SPL"))
    c.fail(*t, fmt::format("{} approximation is not supported: use C_DIS with $APO.CDIS", t->text));
  return false;
}

std::optional<double> take_circular_angle(KrlTokenCursor& c) {
  if (!c.take_punct(',')) return std::nullopt;
  const KrlToken& ca = c.take("CA");
  if (ca.kind != Kind::name || ca.text != "CA") c.fail(ca, "expected CA angle after the target");
  const double angle = c.number("the circular angle");
  if (angle == 0.0) c.fail(ca, "CA 0 is not a circle");
  if (std::abs(angle) > max_circular_angle_deg)
    c.fail(ca, fmt::format("CA must be within +-{} degrees", max_circular_angle_deg));
  return angle;
}

}  // namespace nurbsd::interp::krl
