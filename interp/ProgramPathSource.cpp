#include "interp/ProgramPathSource.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "interp/ProgramError.hpp"
#include "interp/WorkCoordinates.hpp"
#include "planner/orientation/RotationalInterpolation.hpp"
#include "planner/trajectory/TurnOnSpot.hpp"

namespace nurbsd::interp {

namespace {

int rank(StopWait wait) {
  switch (wait) {
    case StopWait::none: return 0;
    case StopWait::spindle_at_speed: return 1;
    case StopWait::optional_stop: return 2;
    case StopWait::operator_resume: return 3;
  }
  return 0;
}

// A stop waits for the most its codes ask; the reasons of those that ask as much are all told.
void ask(ProgramStop& stop, StopWait wait, std::string reason) {
  if (rank(wait) < rank(stop.wait)) return;
  if (rank(wait) > rank(stop.wait)) stop.reason.clear();
  stop.wait = wait;
  stop.reason += (stop.reason.empty() ? "" : "; ") + reason;
}

bool is_rapid(const MotionBlock& block) { return std::holds_alternative<RapidMove>(block.payload); }

}  // namespace

ProgramPathSource::ProgramPathSource(GcodeInterpreter& interpreter, const Eigen::Vector3d& start_machine)
    : interpreter_(&interpreter), builder_(start_machine) {
  const InterpreterSettings& settings = interpreter.settings();
  if (settings.machine_codes) check_.emplace(*settings.machine_codes, interpreter.tools());
}

void ProgramPathSource::set_orientation(planner::OrientationMode mode, const Eigen::Quaterniond& tool) {
  if (mode != planner::OrientationMode::fixed_orient && mode != planner::OrientationMode::x_tangent_pose)
    throw std::invalid_argument(std::string(planner::to_string(mode)) +
                                " needs a target orientation per move, which G-code's XYZ does not give");
  orientation_mode_ = mode;
  tool_ = tool.normalized();
  facing_ = tool_;
}

std::optional<MotionBlock> ProgramPathSource::next_block() {
  if (held_) {
    std::optional<MotionBlock> block = std::move(held_);
    held_.reset();
    return block;
  }
  std::optional<MotionBlock> block = interpreter_->next_block();
  if (!block) return block;
  ++blocks_;
  if (check_) check_->check(*block);
  return block;
}

void ProgramPathSource::gather(const MachineEvent& event, const MotionBlock& block) {
  if (!gathering_) {
    gathering_.emplace();
    gathering_->at = block.source;
    gathering_offset_ = machine_offset(block.modal);
  }
  ProgramStop& stop = *gathering_;
  stop.events.push_back(event);
  const int line = block.source.line;
  switch (event.kind) {
    case EventKind::pause:
      ask(stop, StopWait::operator_resume, fmt::format("M{:g} at line {}", event.value, line));
      break;
    case EventKind::optional_pause: ask(stop, StopWait::optional_stop, fmt::format("M1 at line {}", line)); break;
    case EventKind::tool_change: {
      const int tool = static_cast<int>(event.value);
      if (tool != loaded_tool_)
        ask(stop, StopWait::operator_resume, fmt::format("change to tool {} (M6 at line {})", tool, line));
      loaded_tool_ = tool;
      // As in LinuxCNC: the spindle is stopped by the change, and the program starts it again.
      spindle_direction_ = 0;
      spindle_wait_ = false;
      break;
    }
    case EventKind::tool_set: loaded_tool_ = static_cast<int>(event.value); break;
    case EventKind::spindle_speed:
      spindle_rpm_ = event.value;
      spindle_wait_ = spindle_direction_ != 0 && spindle_rpm_ > 0.0;
      break;
    case EventKind::spindle_clockwise:
    case EventKind::spindle_counter_clockwise:
      spindle_direction_ = event.kind == EventKind::spindle_clockwise ? 1 : -1;
      spindle_wait_ = spindle_rpm_ > 0.0;
      break;
    case EventKind::spindle_stop:
    case EventKind::program_end:
      spindle_direction_ = 0;
      spindle_wait_ = false;
      break;
    default: break;
  }
}

planner::PathItem ProgramPathSource::stop_item(ProgramStop stop, int line, const Eigen::Vector3d& offset_mm) {
  planner::PathItem item;
  item.line = line;
  item.offset_mm = offset_mm;
  item.wait = stop.wait != StopWait::none;
  item.event = stops_->add(std::move(stop));
  last_blends_ = false;  // the machine is at rest there
  return item;
}

planner::PathItem ProgramPathSource::gathered_stop() {
  ProgramStop stop = std::move(*gathering_);
  gathering_.reset();
  const int line = stop.at.line;
  return stop_item(std::move(stop), line, gathering_offset_);
}

std::optional<planner::PathItem> ProgramPathSource::next() {
  if (pending_) {
    std::optional<planner::PathItem> item = std::move(pending_);
    pending_.reset();
    return item;
  }
  while (std::optional<MotionBlock> block = next_block()) {
    if (const auto* event = std::get_if<MachineEvent>(&block->payload)) {
      if (stops_ && gathering_ && rank(gathering_->wait) >= rank(StopWait::optional_stop)) {
        // Codes after a stop for the operator run once the operator lets the program go on: after M6
        // the spindle starts with the new tool in it, not while it is changed.
        held_ = std::move(block);
        return gathered_stop();
      }
      if (stops_) {
        gather(*event, *block);
        continue;
      }
      // No machine runs the codes: M0/M1 bring the motion to rest and it goes on.
      if (event->kind == EventKind::pause || event->kind == EventKind::optional_pause) {
        last_blends_ = false;
        planner::PathItem item;
        item.line = block->source.line;
        item.offset_mm = machine_offset(block->modal);
        return item;
      }
      continue;
    }
    if (gathering_) {
      // The run of codes ends here: its stop first, then this block.
      held_ = std::move(block);
      return gathered_stop();
    }
    if (const auto* dwell = std::get_if<Dwell>(&block->payload)) {
      last_blends_ = false;
      planner::PathItem item;
      item.line = block->source.line;
      item.offset_mm = machine_offset(block->modal);
      item.stop_s = dwell->seconds;
      return item;
    }
    // A cut waits for the spindle started before it; a rapid away from the part does not.
    if (stops_ && spindle_wait_ && !is_rapid(*block)) {
      spindle_wait_ = false;
      ProgramStop stop;
      stop.at = block->source;
      stop.wait = StopWait::spindle_at_speed;
      stop.spindle_rpm = spindle_direction_ * spindle_rpm_;
      stop.reason = fmt::format("spindle coming up to {:g} rpm before the cut at line {}", spindle_rpm_,
                                block->source.line);
      const int line = block->source.line;
      const Eigen::Vector3d offset = machine_offset(block->modal);
      held_ = std::move(block);
      return stop_item(std::move(stop), line, offset);
    }
    if (std::optional<planner::PathItem> item = move_item(*block)) return turned_onto(std::move(*item), block->source);
  }
  if (gathering_) return gathered_stop();
  return std::nullopt;
}

std::optional<planner::PathItem> ProgramPathSource::move_item(MotionBlock& block) {
  std::optional<BuiltCurve> built = builder_.build(block);
  if (!built) return std::nullopt;
  ++moves_;
  planner::PathItem item;
  item.line = block.source.line;
  item.offset_mm = machine_offset(block.modal);
  item.curve = std::move(built->curve);
  item.table = std::move(built->table);
  item.rapid = is_rapid(block);
  item.feed_mm_s = block.modal.feed_mm_s;
  item.exact_stop = block.modal.path_mode == PathMode::exact_stop;
  if (orientation_mode_ != planner::OrientationMode::fixed_orient) {
    try {
      item.orientation = planner::make_rotational_interpolation(
          {orientation_mode_, tool_, tool_, item.table->length(), planner::TangentReference{}}, *item.curve);
    } catch (const std::invalid_argument& e) {
      // E.g. a vertical move under X_TANGENT_POSE: its tangent is the surface normal.
      throw ProgramError(block.source, e.what());
    }
  }
  // G64 P: this block's end may be rounded; G64 alone: by the machine's blend tolerance.
  if (!item.exact_stop)
    item.blend_tolerance_mm = block.modal.blend_tolerance_mm.value_or(interpreter_->settings().blend_tolerance_mm);
  return item;
}

planner::PathItem ProgramPathSource::turned_onto(planner::PathItem item, const SourceLocation& at) {
  const bool blends_in = last_blends_;
  last_blends_ = item.blend_tolerance_mm > 0.0;
  if (!item.orientation) return item;
  const planner::Curve& curve = *item.curve;
  const Eigen::Quaterniond begins = item.orientation->orientation(0.0, curve.derivatives(curve.u_begin(), 3));
  const Eigen::Quaterniond from = facing_;
  facing_ = item.orientation->orientation(1.0, curve.derivatives(curve.u_end(), 3));
  if (blends_in || from.angularDistance(begins) < planner::kMinTurnRad) return item;
  // Tool X turns onto the path where the move starts, at rest.
  planner::TurnOnSpotInput in{curve.point(curve.u_begin()), from, begins, std::numeric_limits<double>::infinity(),
                              turn_limits_.max_orientation_accel_rad_s2, turn_limits_, item.line};
  planner::PathItem turn;
  try {
    turn = planner::make_turn_on_spot(in);
  } catch (const std::invalid_argument& e) {
    throw ProgramError(at, fmt::format("the tool turns {:.3f} deg on the spot where this move starts ({}: "
                                       "tool X onto the path), and {}",
                                       from.angularDistance(begins) * 180.0 / M_PI,
                                       planner::to_string(orientation_mode_), e.what()));
  }
  turn.offset_mm = item.offset_mm;
  pending_ = std::move(item);
  return turn;
}

Eigen::Vector3d start_position(const InterpreterSettings& settings) {
  const auto g54 = settings.work_offsets.find(54);
  Eigen::Vector3d origin = g54 != settings.work_offsets.end() ? g54->second : Eigen::Vector3d::Zero();
  // G54 as the last job left it (the parameter file), where it says.
  for (int i = 0; i < 3; ++i)
    if (auto kept = settings.parameters.find(parameter::system_base(1) + i); kept != settings.parameters.end())
      origin[i] = kept->second;
  return settings.start_mm + origin;
}

}  // namespace nurbsd::interp
