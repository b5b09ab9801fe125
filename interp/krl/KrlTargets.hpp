#pragma once
// The last Cartesian or joint target of a KRL program: a partial target takes what it leaves out from it.

#include <array>
#include <optional>

#include "interp/krl/KrlTokenCursor.hpp"
#include "interp/krl/KrlValue.hpp"
#include "interp/krl/KrlValueReader.hpp"
#include "interp/krl/RobotBlock.hpp"

namespace nurbsd::interp::krl {

class KrlTargets {
 public:
  // Completes v from the last target of its family; at: where v began, for the error.
  void complete(const KrlTokenCursor& c, KrlValue& v, const KrlToken& at) const;

  // A Cartesian target at the cursor, completed; it becomes the last target.
  RobotPose read_cartesian(KrlTokenCursor& c, const KrlValueReader& values, const char* what);
  // A CIRC/SCIRC auxiliary point: completed like a target, but the last target stays the start.
  RobotPose read_auxiliary(KrlTokenCursor& c, const KrlValueReader& values, const char* what);

  void set_cartesian(const KrlValue& v);  // a complete Cartesian value
  void set_axes(const std::array<double, 6>& deg);
  // A curve that ends on v (X Y Z, and A B C when with_abc) moves the last Cartesian target there.
  void end_at(const KrlValue& v, bool with_abc);

  const std::optional<KrlValue>& cartesian() const { return cartesian_; }

 private:
  KrlValue read_complete(KrlTokenCursor& c, const KrlValueReader& values, const char* what) const;

  std::optional<KrlValue> cartesian_;
  std::optional<std::array<double, 6>> axes_;
};

}  // namespace nurbsd::interp::krl
