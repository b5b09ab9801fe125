#include "interp/MotionBlock.hpp"

namespace nurbsd::interp {

const char* to_string(EventKind kind) {
  switch (kind) {
    case EventKind::spindle_speed: return "spindle speed";
    case EventKind::spindle_clockwise: return "spindle clockwise";
    case EventKind::spindle_counter_clockwise: return "spindle counter-clockwise";
    case EventKind::spindle_stop: return "spindle stop";
    case EventKind::constant_surface_speed: return "constant surface speed";
    case EventKind::constant_rpm: return "constant rpm";
    case EventKind::coolant_mist: return "coolant mist";
    case EventKind::coolant_flood: return "coolant flood";
    case EventKind::coolant_off: return "coolant off";
    case EventKind::tool_select: return "tool select";
    case EventKind::tool_change: return "tool change";
    case EventKind::tool_set: return "tool set";
    case EventKind::pause: return "pause";
    case EventKind::optional_pause: return "optional pause";
    case EventKind::program_end: return "program end";
    case EventKind::nurbs_method: return "NURBS method";
    case EventKind::output_on: return "output on";
    case EventKind::output_off: return "output off";
  }
  return "?";
}

}  // namespace nurbsd::interp
