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

void ProgramPathSource::set_orientation(planner::OrientationMode mode, const Eigen::Quaterniond& tool) {
  if (mode != planner::OrientationMode::fixed_orient && mode != planner::OrientationMode::x_tangent_pose)
    throw std::invalid_argument(std::string(planner::to_string(mode)) +
                                " needs a target orientation per move, which G-code's XYZ does not give");
  orientation_mode_ = mode;
  tool_ = tool.normalized();
  facing_ = tool_;
}

std::optional<planner::PathItem> ProgramPathSource::next() {
  if (pending_) {
    std::optional<planner::PathItem> item = std::move(pending_);
    pending_.reset();
    return item;
  }
  while (std::optional<MotionBlock> block = interpreter_->next_block()) {
    ++blocks_;
    planner::PathItem item;
    item.line = block->source.line;
    item.offset_mm = machine_offset(block->modal);
    if (const auto* dwell = std::get_if<Dwell>(&block->payload)) {
      last_blends_ = false;
      item.stop_s = dwell->seconds;
      return item;
    }
    if (const auto* event = std::get_if<MachineEvent>(&block->payload)) {
      // M0/M1: nobody presses resume offline; the machine comes to rest and goes on.
      if (event->kind == EventKind::pause || event->kind == EventKind::optional_pause) {
        last_blends_ = false;
        return item;
      }
      continue;
    }
    std::optional<BuiltCurve> built = builder_.build(*block);
    if (!built) continue;
    ++moves_;
    item.curve = std::move(built->curve);
    item.table = std::move(built->table);
    item.rapid = std::holds_alternative<RapidMove>(block->payload);
    item.feed_mm_s = block->modal.feed_mm_s;
    item.exact_stop = block->modal.path_mode == PathMode::exact_stop;
    if (orientation_mode_ != planner::OrientationMode::fixed_orient) {
      try {
        item.orientation = planner::make_rotational_interpolation(
            {orientation_mode_, tool_, tool_, item.table->length(), planner::TangentReference{}}, *item.curve);
      } catch (const std::invalid_argument& e) {
        // E.g. a vertical move under X_TANGENT_POSE: its tangent is the surface normal.
        throw ProgramError(block->source, e.what());
      }
    }
    // G64 P: this block's end may be rounded; G64 alone: by the machine's blend tolerance.
    if (!item.exact_stop)
      item.blend_tolerance_mm = block->modal.blend_tolerance_mm.value_or(interpreter_->settings().blend_tolerance_mm);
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
      throw ProgramError(block->source, fmt::format("the tool turns {:.3f} deg on the spot where this move starts ({}: "
                                                    "tool X onto the path), and {}",
                                                    from.angularDistance(begins) * 180.0 / M_PI,
                                                    planner::to_string(orientation_mode_), e.what()));
    }
    turn.offset_mm = item.offset_mm;
    pending_ = std::move(item);
    return turn;
  }
  return std::nullopt;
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
