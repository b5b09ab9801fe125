#pragma once
// What the interpreter hands to the planner: typed blocks of plain data, one per move, dwell or
// machine event, in program order. No geometry is evaluated here; the planner's builder turns
// these into curves.
//
// Positions are in mm; the machine position of a point p is p + modal.work_offset_mm +
// modal.tool_offset_mm. With no XY rotation (G10 L2 R) in force p is the program's own coordinates;
// under a rotation the interpreter has rotated the move already, and p is only machine minus offsets.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "interp/SourceLocation.hpp"
#include "planner/geometry/ArcDirection.hpp"

namespace nurbsd::interp {

enum class Plane { xy, zx, yz };  // G17, G18, G19

enum class PathMode { exact_stop, blend };  // G61, G64

// The modal state that matters to motion, as it stood when the block was read.
struct MotionModal {
  double feed_mm_s = 0.0;                  // F (units/min) converted to mm/s
  PathMode path_mode = PathMode::blend;
  std::optional<double> blend_tolerance_mm;  // G64 P; empty: blend without a stated tolerance
  Plane plane = Plane::xy;
  bool program_in_inches = false;          // G20: the program's numbers were inches (all here is mm)
  int work_offset_code = 54;               // G54..G59 (591..593 for G59.1..G59.3)
  Eigen::Vector3d work_offset_mm = Eigen::Vector3d::Zero();  // the work origin plus G92/G52's offset
  Eigen::Vector3d tool_offset_mm = Eigen::Vector3d::Zero();  // G43 H: (0, 0, tool length)
};

struct RapidMove {  // G0
  Eigen::Vector3d end = Eigen::Vector3d::Zero();
};

struct LinearMove {  // G1
  Eigen::Vector3d end = Eigen::Vector3d::Zero();
};

using planner::ArcDirection;  // G2 clockwise, G3 counter-clockwise, seen from +normal

// G2/G3: a circle in the plane through start with the given centre, turning about normal;
// end may leave the plane along normal (a helix). start == end in the plane is a full circle.
struct ArcMove {
  Eigen::Vector3d start = Eigen::Vector3d::Zero();
  Eigen::Vector3d end = Eigen::Vector3d::Zero();     // includes the helical end along normal
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // at start's height along normal
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ(); // +Z for G17, +Y for G18, +X for G19
  ArcDirection direction = ArcDirection::counter_clockwise;
  int extra_turns = 0;  // full turns beyond the first (G2/G3 P minus 1)
};

enum class NurbsDialect {
  fanuc_g06_2,     // G06.2 / G6.2 P K X Y Z R
  linuxcnc_g5_2,   // G5.2 X Y P L ... G5.3: knots generated uniform and clamped
};

// A rational B-spline as the program gave it: knots.size() == control_points.size() + order.
struct NurbsMove {
  int order = 4;  // degree + 1
  std::vector<double> knots;
  std::vector<double> weights;
  std::vector<Eigen::Vector3d> control_points;
  NurbsDialect dialect = NurbsDialect::fanuc_g06_2;
};

struct Dwell {  // G4 P
  double seconds = 0.0;
};

enum class EventKind {
  spindle_speed,          // S: value = rpm (G97) or surface speed (G96), as programmed
  spindle_clockwise,      // M3
  spindle_counter_clockwise,  // M4
  spindle_stop,           // M5
  constant_surface_speed,  // G96
  constant_rpm,           // G97
  coolant_mist,           // M7
  coolant_flood,          // M8
  coolant_off,            // M9
  tool_select,            // T: value = tool number
  tool_change,            // M6: value = tool number now loaded
  tool_set,               // M61 Q: value = the tool in the spindle (no change, no stop)
  pause,                 // M0, M60: value = 0 or 60
  optional_pause,         // M1
  program_end,            // M2, M30
  nurbs_method,           // LinuxCNC G6.2 Q: value = Q, reported before its curve
  output_on,              // M62, M64: value = P, the output number
  output_off,             // M63, M65: value = P
};

// (MSG,...) and (DEBUG,...) comments: text for the operator, in program order; no motion.
struct OperatorMessage {
  std::string text;
  bool debug = false;  // (DEBUG,...): with its parameters' values
};

struct MachineEvent {
  EventKind kind = EventKind::program_end;
  double value = 0.0;
};

using MotionPayload = std::variant<RapidMove, LinearMove, ArcMove, NurbsMove, Dwell, MachineEvent, OperatorMessage>;

struct MotionBlock {
  MotionPayload payload;
  SourceLocation source;  // the word that made it (the motion code, or the first word of the block)
  MotionModal modal;
};

const char* to_string(EventKind kind);

}  // namespace nurbsd::interp
