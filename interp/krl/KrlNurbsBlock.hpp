#pragma once
// NURBS DEGREE n ... ENDNURBS: NCP control poses and KNOTS gathered into one NurbsPoseMove, checked as
// a curve by the planner's Nurbs when the block ends.

#include <utility>

#include "interp/krl/KrlTargets.hpp"
#include "interp/krl/KrlTokenCursor.hpp"
#include "interp/krl/KrlValueReader.hpp"
#include "interp/krl/RobotBlock.hpp"

namespace nurbsd::interp::krl {

class KrlNurbsBlock {
 public:
  // The NURBS DEGREE n line.
  static KrlNurbsBlock open(KrlTokenCursor& c);

  // A statement inside the block: NCP, KNOTS, or ENDNURBS, which returns true and leaves move() complete.
  bool read(KrlTokenCursor& c, const KrlValueReader& values, const RobotModal& modal, KrlTargets& targets);

  const SourceLocation& at() const { return at_; }  // the NURBS line
  bool approximated() const { return approximated_; }
  NurbsPoseMove& move() { return move_; }

 private:
  KrlNurbsBlock(SourceLocation at, int degree);
  void control_pose(KrlTokenCursor& c, const KrlToken& head, const KrlValueReader& values, const RobotModal& modal,
                    KrlTargets& targets);

  SourceLocation at_;
  NurbsPoseMove move_;
  bool has_knots_ = false;
  bool approximated_ = false;
};

}  // namespace nurbsd::interp::krl
