#include "interp/krl/KrlTargets.hpp"

namespace nurbsd::interp::krl {

void KrlTargets::complete(const KrlTokenCursor& c, KrlValue& v, const KrlToken& at) const {
  const bool complete = v.values[0] && v.values[1] && v.values[2] && v.values[3] && v.values[4] && v.values[5];
  if (complete) return;
  if (is_axis(v.type)) {
    if (!axes_) c.fail(at, "a partial AXIS target needs a joint target before it");
    for (int i = 0; i < 6; ++i)
      if (!v.values[i]) v.values[i] = (*axes_)[i];
  } else {
    if (!cartesian_) c.fail(at, "a partial Cartesian target needs a complete Cartesian target before it");
    for (int i = 0; i < 6; ++i)
      if (!v.values[i]) v.values[i] = cartesian_->values[i];
  }
}

KrlValue KrlTargets::read_complete(KrlTokenCursor& c, const KrlValueReader& values, const char* what) const {
  const KrlToken& at = c.upcoming();
  KrlValue v = values.read(c, KrlValue::Type::pos, what);
  complete(c, v, at);
  return v;
}

RobotPose KrlTargets::read_cartesian(KrlTokenCursor& c, const KrlValueReader& values, const char* what) {
  const KrlValue v = read_complete(c, values, what);
  set_cartesian(v);
  return {frame_of(v), v.status, v.turn};
}

RobotPose KrlTargets::read_auxiliary(KrlTokenCursor& c, const KrlValueReader& values, const char* what) {
  const KrlValue v = read_complete(c, values, what);
  return {frame_of(v), v.status, v.turn};
}

void KrlTargets::set_cartesian(const KrlValue& v) {
  cartesian_ = v;
  axes_.reset();
}

void KrlTargets::set_axes(const std::array<double, 6>& deg) {
  axes_ = deg;
  cartesian_.reset();
}

void KrlTargets::end_at(const KrlValue& v, bool with_abc) {
  for (int i = 0; i < 3; ++i) cartesian_->values[i] = v.values[i];
  if (with_abc)
    for (int i = 3; i < 6; ++i) cartesian_->values[i] = v.values[i];
}

}  // namespace nurbsd::interp::krl
