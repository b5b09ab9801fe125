#pragma once
// The machine codes of a program that the motion stops for: spindle, coolant and outputs, tool
// changes and program stops. ProgramPathSource turns each run of them into a stop of the path (the
// machine comes to rest there, PathItem::event numbers it) and keeps the codes here until whoever
// runs the path reaches that stop and takes them (machine::MachineCodeRunner).

#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "interp/MotionBlock.hpp"

namespace nurbsd::interp {

// What a stop waits for before the motion goes on.
enum class StopWait {
  none,              // the codes apply and the motion goes on at once
  operator_resume,   // M0, M60, M6 to another tool: until the operator resumes
  optional_stop,     // M1: as operator_resume while the optional-stop switch is on
  spindle_at_speed,  // before a feed move: until the spindle runs at its commanded speed
};

const char* to_string(StopWait wait);

struct ProgramStop {
  std::uint64_t number = 0;  // 1, 2, ... in program order (PathItem::event)
  SourceLocation at;         // the first code's word
  std::vector<MachineEvent> events;
  StopWait wait = StopWait::none;
  std::string reason;        // why it waits, for the status: "M0 at line 12", "change to tool 2 (M6 at line 3)"
  double spindle_rpm = 0.0;  // spindle_at_speed: the speed it waits for (S, signed: M4 negative)
};

class ProgramStops {
 public:
  // Numbers the stop and keeps it; returns its number.
  std::uint64_t add(ProgramStop stop);
  // The stop numbered `number`, taken out with every one before it (the motion has passed them).
  std::optional<ProgramStop> take(std::uint64_t number);
  std::size_t size() const { return stops_.size(); }

 private:
  std::deque<ProgramStop> stops_;
  std::uint64_t next_ = 1;
};

}  // namespace nurbsd::interp
