#pragma once
// What the trajectory pulls from the program side, one item at a time: a move as a planner curve
// in machine coordinates, or a stop that lasts a while (dwell, pause). Kept free of any G-code
// type so the planner never depends on the interpreter (interp/ProgramPathSource adapts it).

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>

#include "planner/arclength/ArcLengthTable.hpp"
#include "planner/geometry/Curve.hpp"
#include "planner/joints/JointMove.hpp"
#include "planner/orientation/RotationalInterpolation.hpp"
#include "planner/trajectory/SourceLines.hpp"

namespace nurbsd::planner {

struct PathItem {
  std::unique_ptr<const Curve> curve;  // machine coordinates, mm; null for a stop
  std::unique_ptr<const ArcLengthTable> table;  // of curve, built where the curve's source is known
  // The tool orientation along curve (a robot move); null: the machine's fixed tool orientation.
  std::unique_ptr<const RotationalInterpolation> orientation;
  // A joint-space move (KRL PTP): curve is then a virtual line of JointMove's length from the start
  // point, whose path fraction is the joints' (its points mean nothing; setpoint writers take the
  // joints and their forward kinematics). Planned rest to rest at the machine's path limits.
  std::unique_ptr<const JointMove> joint_move;
  // A turn on the spot (make_turn_on_spot): curve is a virtual line of the turn's length from the tool
  // point, whose points mean nothing: the tool stays at its start while `orientation` turns with the
  // path fraction. Planned rest to rest, like a joint move.
  bool turn_on_spot = false;
  double feed_mm_s = 0.0;              // programmed feed (ignored for rapids)
  bool rapid = false;                  // G0: at the machine's rapid speed
  bool exact_stop = false;             // G61: come to rest at the end of this move
  // G64 P / KRL C_DIS: the corner into the next move may be rounded by a blend within this, mm;
  // 0: no blend (the corner is passed at the junction's speed limit, or stopped at).
  double blend_tolerance_mm = 0.0;
  // The program's own orientation speed limit ($VEL.ORI1), rad/s; the machine's applies as well.
  double max_orientation_speed_rad_s = std::numeric_limits<double>::infinity();
  double stop_s = 0.0;                 // for a stop: how long to stay at rest
  // For a stop: the machine stays at rest there until PathPlanner::release_stop(), whatever stop_s
  // says (a program stop, a tool change, the spindle coming up to speed).
  bool wait = false;
  // For a stop: the number under which the source keeps what happens there (the machine codes of a
  // program); the planner hands it on with the time the machine comes to rest (PathPlanner::take_stop).
  // 0: nothing but the stop itself.
  std::uint64_t event = 0;
  int line = 0;                        // source line of the block
  std::unique_ptr<const SourceLines> lines;  // a curve of many lines (LineRunFitter): line along it
  Eigen::Vector3d offset_mm = Eigen::Vector3d::Zero();  // machine - program coordinates
};

class PathSource {
 public:
  virtual ~PathSource() = default;
  // The next item in program order; empty at the end. May throw (a bad program).
  virtual std::optional<PathItem> next() = 0;
};

}  // namespace nurbsd::planner
