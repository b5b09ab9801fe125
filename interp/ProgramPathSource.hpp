#pragma once
// The planner's PathSource over a G-code program: pulls blocks from the interpreter on demand,
// turns moves into curves (CurveBuilder), dwells and pauses into stops, and counts the rest
// (spindle, coolant, tool events), which have no motion of their own.

#include <cstddef>

#include "interp/CurveBuilder.hpp"
#include "interp/GcodeInterpreter.hpp"
#include "planner/limits/MotionLimits.hpp"
#include "planner/orientation/OrientationMode.hpp"
#include "planner/trajectory/PathSource.hpp"

namespace nurbsd::interp {

class ProgramPathSource final : public planner::PathSource {
 public:
  // Keeps a reference to the interpreter. start_machine: the machine's position before the program.
  ProgramPathSource(GcodeInterpreter& interpreter, const Eigen::Vector3d& start_machine)
      : interpreter_(&interpreter), builder_(start_machine) {}

  // How the tool turns along G-code moves on a robot: FixedOrient (the default) leaves each item's
  // orientation null, the machine's fixed one; XTangentPose turns tool X along the path, keeping the
  // tool's roll about it as `tool` has it. Throws std::invalid_argument for the modes that need a
  // target orientation, which G-code's XYZ does not give.
  void set_orientation(planner::OrientationMode mode, const Eigen::Quaterniond& tool);
  // The machine's limits for a turn on the spot: under XTangentPose a move whose start does not point
  // tool X along its tangent, where the move before does not blend into it (the program's first, or
  // after a stop or an exact-stop corner), is preceded by a planner::make_turn_on_spot onto it.
  void set_turn_limits(const planner::MotionLimits& limits) { turn_limits_ = limits; }

  std::optional<planner::PathItem> next() override;

  std::size_t blocks() const { return blocks_; }  // every block read, events included
  std::size_t moves() const { return moves_; }    // moves that became curves

 private:
  GcodeInterpreter* interpreter_;
  CurveBuilder builder_;
  std::size_t blocks_ = 0;
  std::size_t moves_ = 0;
  planner::OrientationMode orientation_mode_ = planner::OrientationMode::fixed_orient;
  Eigen::Quaterniond tool_ = Eigen::Quaterniond::Identity();
  planner::MotionLimits turn_limits_;
  Eigen::Quaterniond facing_ = Eigen::Quaterniond::Identity();  // the tool's orientation where the last move ends
  bool last_blends_ = false;  // the last move may blend into the next
  std::optional<planner::PathItem> pending_;  // the move after a turn on the spot
};

// Where a program starts, in machine coordinates: settings.start_mm in G54.
Eigen::Vector3d start_position(const InterpreterSettings& settings);

}  // namespace nurbsd::interp
