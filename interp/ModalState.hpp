#pragma once
// The interpreter's modal state between blocks (the codes that stay in force until changed).

#include <Eigen/Core>
#include <optional>

#include "interp/MotionBlock.hpp"

namespace nurbsd::interp {

enum class MotionMode { none, rapid, linear, arc_clockwise, arc_counter_clockwise, canned_cycle };

// A canned cycle's values, kept from block to block while its motion mode stays (as LinuxCNC).
struct CycleState {
  int code = 0;              // 730, 810, ... (10 * the G number)
  double r = 0;              // R as written, mm: the retract plane along the plane's normal
  bool has_r = false;
  double depth = 0;          // the bottom as written (Z in G17), mm
  bool has_depth = false;
  std::optional<double> q;   // G73/G83 peck, mm
  double dwell_s = 0;        // G82/G89 P
  // Where the drill stood along the normal at the first cycle block since the last non-cycle
  // motion (G98 returns there); kept when one cycle code follows another.
  std::optional<double> initial_level;
};

struct ModalState {
  MotionMode motion = MotionMode::none;  // G80 at the start, as in LinuxCNC
  bool absolute = true;                  // G90 / G91
  bool arc_centre_absolute = false;      // G90.1 / G91.1
  bool inches = false;                   // G20 / G21
  Plane plane = Plane::xy;
  double feed_per_min = 0;               // F as programmed: program units per minute
  PathMode path_mode = PathMode::blend;
  std::optional<double> blend_tolerance_mm;
  bool retract_to_r = false;             // G99 (R plane) or G98 (where the cycle began)
  CycleState cycle;
  int work_offset_code = 54;
  Eigen::Vector3d work_offset_mm = Eigen::Vector3d::Zero();  // machine - program, without the tool
  Eigen::Vector3d tool_offset_mm = Eigen::Vector3d::Zero();
  int selected_tool = 0;
  int loaded_tool = 0;
  int length_offset_tool = 0;            // G43 H (0: none, or G43.1)

  double mm_per_unit() const { return inches ? 25.4 : 1.0; }

  MotionModal snapshot() const {
    MotionModal m;
    m.feed_mm_s = feed_per_min * mm_per_unit() / 60.0;
    m.path_mode = path_mode;
    m.blend_tolerance_mm = blend_tolerance_mm;
    m.plane = plane;
    m.program_in_inches = inches;
    m.work_offset_code = work_offset_code;
    m.work_offset_mm = work_offset_mm;
    m.tool_offset_mm = tool_offset_mm;
    return m;
  }
};

}  // namespace nurbsd::interp
