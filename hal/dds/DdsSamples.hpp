#pragma once
// The three samples of the nurbsd DDS contract (nurbsd.idl) as C++ values, so that the daemon
// and its clients never touch the idlc-generated C structs.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace nurbsd::hal {

struct CommandSample {
  std::string machine;
  std::uint64_t id = 0;
  std::string verb;
  std::string argument;
  std::string client;  // what the sender calls itself: shown, never trusted
  std::uint32_t lifetime_ms = 0;  // 0: the daemon's default lifetime
  std::string sender;  // not on the wire: the authenticated writer, filled in by the daemon's channel
};

struct ReplySample {
  std::string machine;
  std::uint64_t id = 0;
  bool accepted = false;
  std::string message;
  std::string sender;  // the authenticated identity the daemon saw write the command
};

struct StatusSample {
  std::string machine;
  std::string state;
  std::string program;
  std::int32_t line = 0;
  double progress = 0.0;
  std::array<double, 3> position{};
  std::vector<double> joints;
  double feed_mm_s = 0.0;
  double feed_override = 1.0;
  std::uint64_t cycles = 0;
  std::uint64_t overruns = 0;
  double max_cycle_us = 0.0;
  std::string error;
  std::string homed;      // joint names, comma-separated (machines with [homing])
  std::string not_homed;
  std::string stop;
  double spindle_commanded_rpm = 0.0;
  double spindle_actual_rpm = 0.0;
  std::string spindle_direction = "off";
  bool spindle_at_speed = false;
  double spindle_override = 1.0;
  bool mist = false;
  bool flood = false;
  std::uint32_t outputs = 0;
  bool optional_stop = true;
  std::int32_t tool = 0;
};

}  // namespace nurbsd::hal
