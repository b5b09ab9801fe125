#pragma once
// The planner's PathSource over a G-code program: pulls blocks from the interpreter on demand,
// turns moves into curves (CurveBuilder), dwells and pauses into stops, and the machine codes
// (spindle, coolant, outputs, tool changes) into stops too once someone keeps them (keep_stops):
// the machine comes to rest at each run of them, and waits there where they ask it to (M0, M1,
// M60, M6 to another tool; the spindle reaching its speed before the next feed move). The machine
// file's settings check every code (MachineCodeCheck) as the blocks come.

#include <cstddef>
#include <optional>

#include "interp/CurveBuilder.hpp"
#include "interp/GcodeInterpreter.hpp"
#include "interp/MachineCodeCheck.hpp"
#include "interp/ProgramStops.hpp"
#include "planner/limits/MotionLimits.hpp"
#include "planner/orientation/OrientationMode.hpp"
#include "planner/trajectory/PathSource.hpp"

namespace nurbsd::interp {

class ProgramPathSource final : public planner::PathSource {
 public:
  // Keeps a reference to the interpreter. start_machine: the machine's position before the program.
  ProgramPathSource(GcodeInterpreter& interpreter, const Eigen::Vector3d& start_machine);

  // How the tool turns along G-code moves on a robot: FixedOrient (the default) leaves each item's
  // orientation null, the machine's fixed one; XTangentPose turns tool X along the path, keeping the
  // tool's roll about it as `tool` has it. Throws std::invalid_argument for the modes that need a
  // target orientation, which G-code's XYZ does not give.
  void set_orientation(planner::OrientationMode mode, const Eigen::Quaterniond& tool);
  // The machine's limits for a turn on the spot: under XTangentPose a move whose start does not point
  // tool X along its tangent, where the move before does not blend into it (the program's first, or
  // after a stop or an exact-stop corner), is preceded by a planner::make_turn_on_spot onto it.
  void set_turn_limits(const planner::MotionLimits& limits) { turn_limits_ = limits; }

  // Keeps the machine codes in `stops` (by reference) under the numbers of the stops they make, and
  // makes the stops that wait (PathItem::wait). Without it M0 and M1 only bring the machine to rest
  // and the other codes pass (the motion alone, as a planner without a machine sees it).
  void keep_stops(ProgramStops& stops) { stops_ = &stops; }

  std::optional<planner::PathItem> next() override;

  std::size_t blocks() const { return blocks_; }  // every block read, events included
  std::size_t moves() const { return moves_; }    // moves that became curves

 private:
  std::optional<MotionBlock> next_block();
  // Adds an event to the stop being gathered (its first opens it).
  void gather(const MachineEvent& event, const MotionBlock& block);
  planner::PathItem stop_item(ProgramStop stop, int line, const Eigen::Vector3d& offset_mm);
  // The stop of the codes gathered so far, which ends their run.
  planner::PathItem gathered_stop();
  std::optional<planner::PathItem> move_item(MotionBlock& block);
  // The move, or first the turn on the spot that puts tool X onto it (the move then waits in pending_).
  planner::PathItem turned_onto(planner::PathItem item, const SourceLocation& at);

  GcodeInterpreter* interpreter_;
  CurveBuilder builder_;
  std::optional<MachineCodeCheck> check_;  // with the machine file's settings
  ProgramStops* stops_ = nullptr;
  std::optional<ProgramStop> gathering_;   // a run of machine codes, until the next other block
  Eigen::Vector3d gathering_offset_ = Eigen::Vector3d::Zero();
  std::optional<MotionBlock> held_;        // the block that ended a run, given after its stop
  bool spindle_wait_ = false;              // the next feed move waits for the spindle's speed
  double spindle_rpm_ = 0.0;               // S
  int spindle_direction_ = 0;              // 1: M3, -1: M4, 0: stopped
  int loaded_tool_ = 0;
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
