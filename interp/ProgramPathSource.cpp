#include "interp/ProgramPathSource.hpp"

#include <stdexcept>
#include <string>

#include "interp/ProgramError.hpp"
#include "interp/WorkCoordinates.hpp"
#include "planner/orientation/RotationalInterpolation.hpp"

namespace nurbsd::interp {

void ProgramPathSource::set_orientation(planner::OrientationMode mode, const Eigen::Quaterniond& tool) {
  if (mode != planner::OrientationMode::fixed_orient && mode != planner::OrientationMode::x_tangent_pose)
    throw std::invalid_argument(std::string(planner::to_string(mode)) +
                                " needs a target orientation per move, which G-code's XYZ does not give");
  orientation_mode_ = mode;
  tool_ = tool.normalized();
}

std::optional<planner::PathItem> ProgramPathSource::next() {
  while (std::optional<MotionBlock> block = interpreter_->next_block()) {
    ++blocks_;
    planner::PathItem item;
    item.line = block->source.line;
    item.offset_mm = machine_offset(block->modal);
    if (const auto* dwell = std::get_if<Dwell>(&block->payload)) {
      item.stop_s = dwell->seconds;
      return item;
    }
    if (const auto* event = std::get_if<MachineEvent>(&block->payload)) {
      // M0/M1: nobody presses resume offline; the machine comes to rest and goes on.
      if (event->kind == EventKind::pause || event->kind == EventKind::optional_pause) return item;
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
    return item;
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
