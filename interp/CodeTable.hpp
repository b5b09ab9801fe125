#pragma once
// The G and M codes this interpreter knows: each accepted code's modal group, and for codes that
// exist elsewhere but are refused here, why. Codes are keyed by ten times their number, so
// G6.2 and G06.2 are both 62.

#include <optional>
#include <string>

namespace nurbsd::interp {

enum class CodeGroup {
  non_modal,      // G4 G5.3 G10 G28 G28.1 G30 G30.1 G52 G53 G92 G92.1 G92.2 G92.3
  motion,        // G0 G1 G2 G3 G5.2 G6.2 G73 G80 G81 G82 G83 G85 G89
  plane,         // G17 G18 G19
  distance,      // G90 G91
  arc_distance,   // G90.1 G91.1
  feed_mode,      // G94
  units,         // G20 G21
  cutter_comp,    // G40
  tool_length,    // G43 G43.1 G49
  work_offset,    // G54..G59, G59.1..G59.3
  path_control,   // G61 G61.1 G64
  retract_mode,  // G98 G99 (canned cycles)
  spindle_mode,   // G96 G97
  stop,          // M0 M1 M2 M30 M60
  tool_change,    // M6
  spindle,       // M3 M4 M5
  coolant,       // M7 M8 M9 (M7 and M8 may share a line)
  output,        // M62 M63 M64 M65 (digital outputs)
  subprogram,    // M98 M99 (Fanuc)
  count
};

const char* to_string(CodeGroup group);

struct CodeLookup {
  std::optional<CodeGroup> group;  // set when the code is accepted
  std::string refusal;             // otherwise why not
};

// `key` is 10 * the G number.
CodeLookup lookup_g(int key);
CodeLookup lookup_m(int number);

// "G6.2", "G17", "M30": the canonical name for messages.
std::string g_name(int key);

}  // namespace nurbsd::interp
