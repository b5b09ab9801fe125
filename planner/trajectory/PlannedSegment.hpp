#pragma once
// What the planning side hands to the interpolator for one move: its curve and arc-length table,
// a parameter predictor made ready off the real-time path, where it sits on the path, and where it
// came from. Owned through pointers, so a segment moved into a queue keeps its inner references.

#include <Eigen/Core>
#include <cstddef>
#include <memory>

#include "planner/arclength/ArcLengthTable.hpp"
#include "planner/geometry/Curve.hpp"
#include "planner/joints/JointMove.hpp"
#include "planner/arclength/ParameterPredictor.hpp"
#include "planner/orientation/RotationalInterpolation.hpp"
#include "planner/trajectory/SourceLines.hpp"

namespace nurbsd::planner {

struct PlannedSegment {
  // Shared: the pieces a corner blend leaves of one programmed move share its curve and orientation.
  std::shared_ptr<const Curve> curve;
  std::shared_ptr<const ArcLengthTable> table;
  std::unique_ptr<ParameterPredictor> predictor;
  std::shared_ptr<const RotationalInterpolation> orientation;  // null: the machine's fixed one
  std::shared_ptr<const JointMove> joint_move;  // set: a joint-space move (PathItem::joint_move)
  double s_begin = 0.0;  // path length at its start (the lookahead's s), mm
  double feed_mm_s = 0.0;  // programmed feed (a rapid's or joint move's: the machine's path speed)
  std::size_t index = 0; // 0, 1, 2, ... in path order
  int line = 0;          // source line
  std::shared_ptr<const SourceLines> lines;  // null: all of it is `line`
  Eigen::Vector3d offset_mm = Eigen::Vector3d::Zero();  // machine - program coordinates

  double length() const { return table->length(); }
  double s_end() const { return s_begin + table->length(); }
};

}  // namespace nurbsd::planner
