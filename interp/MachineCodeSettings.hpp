#pragma once
// What a machine offers the machine codes of a program, from its machine file ([spindle], [io]):
// S, M3 and M4 need a spindle and a speed in its range, M7 and M8 a coolant output that is wired,
// M62 to M65 an output, and M6 a tool of the tool table (InterpreterSettings::tools).

#include <optional>

namespace nurbsd::interp {

struct SpindleRange {
  double min_rpm = 0.0;  // a speed other than 0 below it is refused
  double max_rpm = 0.0;
  // Feed moves (G1, G2, G3, G5.2, G6.2) only with the spindle turning: a cut with it off is refused.
  bool required_for_feed = false;
};

struct MachineCodeSettings {
  std::optional<SpindleRange> spindle;  // empty: the machine has no spindle
  bool mist = false;                    // M7 has an output
  bool flood = false;                   // M8 has an output
  int digital_outputs = 0;              // M62-M65 P0 to P(n-1)
};

}  // namespace nurbsd::interp
