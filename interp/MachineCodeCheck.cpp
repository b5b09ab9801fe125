#include "interp/MachineCodeCheck.hpp"

#include <fmt/format.h>

#include "interp/ProgramError.hpp"

namespace nurbsd::interp {

namespace {

std::string m_name(EventKind kind) {
  switch (kind) {
    case EventKind::spindle_clockwise: return "M3";
    case EventKind::spindle_counter_clockwise: return "M4";
    case EventKind::coolant_mist: return "M7";
    case EventKind::coolant_flood: return "M8";
    default: return to_string(kind);
  }
}

}  // namespace

void MachineCodeCheck::check(const MotionBlock& block) {
  if (const auto* event = std::get_if<MachineEvent>(&block.payload)) {
    check_event(*event, block.source);
    return;
  }
  const bool cut = std::holds_alternative<LinearMove>(block.payload) || std::holds_alternative<ArcMove>(block.payload) ||
                   std::holds_alternative<NurbsMove>(block.payload);
  if (cut && machine_->spindle && machine_->spindle->required_for_feed && !on_)
    throw ProgramError(block.source, "a feed move with the spindle off: this machine cuts only with the spindle "
                                     "turning ([spindle].required_for_feed); program M3 or M4 with S before it");
}

void MachineCodeCheck::check_event(const MachineEvent& event, const SourceLocation& at) {
  const std::optional<SpindleRange>& spindle = machine_->spindle;
  switch (event.kind) {
    case EventKind::constant_surface_speed:
      throw ProgramError(at, "G96 (constant surface speed) is not supported: it sets the speed from a lathe's X "
                             "radius, which a milling spindle has not; program the speed in rpm (G97 S...)");
    case EventKind::spindle_speed:
      if (!spindle) {
        if (event.value == 0.0) return;
        throw ProgramError(at, fmt::format("S{:g}: this machine has no spindle (no [spindle] in its machine file)",
                                           event.value));
      }
      if (event.value > spindle->max_rpm)
        throw ProgramError(at, fmt::format("S{:g} is above the spindle's maximum of {:g} rpm ([spindle].max_rpm)",
                                           event.value, spindle->max_rpm));
      if (event.value > 0.0 && event.value < spindle->min_rpm)
        throw ProgramError(at, fmt::format("S{:g} is below the spindle's minimum of {:g} rpm ([spindle].min_rpm)",
                                           event.value, spindle->min_rpm));
      rpm_ = event.value;
      return;
    case EventKind::spindle_clockwise:
    case EventKind::spindle_counter_clockwise:
      if (!spindle)
        throw ProgramError(at, m_name(event.kind) + ": this machine has no spindle (no [spindle] in its machine file)");
      if (rpm_ <= 0.0)
        throw ProgramError(at, m_name(event.kind) + " needs a spindle speed: program S (rpm) before or on this line");
      on_ = true;
      return;
    case EventKind::spindle_stop:
    case EventKind::program_end:
      on_ = false;
      return;
    case EventKind::coolant_mist:
    case EventKind::coolant_flood: {
      const bool mist = event.kind == EventKind::coolant_mist;
      if (mist ? !machine_->mist : !machine_->flood)
        throw ProgramError(at, fmt::format("{} ({} coolant): this machine has no output for it ([io].{})",
                                           m_name(event.kind), mist ? "mist" : "flood", mist ? "mist" : "flood"));
      return;
    }
    case EventKind::tool_change: {
      const int tool = static_cast<int>(event.value);
      if (!tools_->find(tool))
        throw ProgramError(at, fmt::format("M6: tool {} is not in the machine's tool table", tool));
      on_ = false;  // the change stops the spindle
      return;
    }
    case EventKind::tool_set:
      if (event.value != 0 && !tools_->find(static_cast<int>(event.value)))  // Q0: the spindle is empty
        throw ProgramError(at, fmt::format("M61: tool {:g} is not in the machine's tool table", event.value));
      return;
    case EventKind::output_on:
    case EventKind::output_off:
      if (event.value >= machine_->digital_outputs)
        throw ProgramError(at, machine_->digital_outputs == 0
                                   ? fmt::format("P{:g}: this machine has no digital outputs for M62-M65 ([io].outputs)",
                                                 event.value)
                                   : fmt::format("P{:g}: this machine has digital outputs P0 to P{} ([io].outputs)",
                                                 event.value, machine_->digital_outputs - 1));
      return;
    default:
      return;
  }
}

}  // namespace nurbsd::interp
