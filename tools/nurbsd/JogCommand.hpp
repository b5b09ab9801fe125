#pragma once
// The argument of the `jog` verb: "[base|tool] AXIS SPEED [DISTANCE]".
//   AXIS      X, Y or Z (a gantry's axes, a robot's tool point), A, B or C (a robot's tool turned about
//             Z, Y or X through the tool point), or a robot joint (A1..A6 or its name)
//   SPEED     mm/s or deg/s, not 0; without DISTANCE its sign is the direction (continuous jog)
//   DISTANCE  mm or deg, signed: an incremental jog by that much at |SPEED|
//   base|tool the frame of a robot's Cartesian jog or turn (default base)
// A continuous jog runs while the same command is repeated (the dead-man keep-alive) at least every
// JogCommand::keep_alive.
#include <chrono>
#include <optional>
#include <string>
#include <string_view>

namespace nurbsd::daemon {

struct JogCommand {
  // A continuous jog stops (on the jerk-limited ramp) this long after its last keep-alive.
  static constexpr std::chrono::milliseconds keep_alive{120};

  enum class Frame { base, tool };
  Frame frame = Frame::base;
  bool frame_given = false;
  std::string axis;                 // as written (case kept for joint names)
  double speed = 0.0;               // signed for continuous jogs
  std::optional<double> distance;   // incremental jogs
  std::string text;                 // the argument as received: equal text = keep-alive

  bool continuous() const { return !distance.has_value(); }
};

struct JogParse {
  std::optional<JogCommand> command;
  std::string error;  // why not, when !command
};

// Syntax and numbers only (finite, speed != 0, distance != 0); the axis is checked against the machine later.
JogParse parse_jog(std::string_view argument);

}  // namespace nurbsd::daemon
