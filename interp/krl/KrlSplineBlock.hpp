#pragma once
// SPLINE ... ENDSPLINE: SPL, SLIN and SCIRC points gathered into one SplineMove.

#include <utility>

#include "interp/krl/KrlTargets.hpp"
#include "interp/krl/KrlTokenCursor.hpp"
#include "interp/krl/KrlValueReader.hpp"
#include "interp/krl/RobotBlock.hpp"

namespace nurbsd::interp::krl {

class KrlSplineBlock {
 public:
  // The SPLINE line.
  static KrlSplineBlock open(KrlTokenCursor& c);

  // A statement inside the block (system variable assignments are the caller's): a point, or
  // ENDSPLINE, which returns true and leaves move() complete.
  bool read(KrlTokenCursor& c, const KrlValueReader& values, const RobotModal& modal, KrlTargets& targets);

  const SourceLocation& at() const { return at_; }  // the SPLINE line
  bool approximated() const { return approximated_; }
  SplineMove& move() { return move_; }

 private:
  explicit KrlSplineBlock(SourceLocation at) : at_(std::move(at)) {}

  SourceLocation at_;
  SplineMove move_;
  bool approximated_ = false;
};

}  // namespace nurbsd::interp::krl
