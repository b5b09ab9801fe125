#pragma once
// The spindle, coolant and outputs of a machine: how its machine file describes them ([spindle],
// [io], [program]) and what the machine codes of a program command them to as the motion reaches
// them (MachineIo). The spindle is a CiA 402 drive in profile velocity mode, the outputs a CiA 401
// digital I/O node; hal/ drives both.

#include <cstdint>
#include <optional>
#include <vector>

namespace nurbsd::machine {

struct SpindleSettings {
  int node = 0;                  // CANopen node-ID of the spindle drive
  double counts_per_rpm = 1.0;   // drive velocity units (0x60FF, 0x606C) per rpm
  double max_rpm = 0.0;
  double min_rpm = 0.0;
  double accel_rpm_s = 0.0;      // its ramp (0x6083, 0x6084), rpm/s
  double at_speed_percent = 2.0; // at speed within this of the commanded speed
  bool required_for_feed = false;
};

struct IoSettings {
  int node = 0;                  // CANopen node-ID of the CiA 401 node; 0: none
  std::optional<int> mist;       // bit of output byte 0x6200:01 that M7 sets
  std::optional<int> flood;      // M8's
  std::vector<int> outputs;      // M62-M65 P0, P1, ...: their bits
};

// What the machine codes command, as of the point of the program the motion has reached.
struct MachineIo {
  double spindle_rpm = 0.0;    // S as programmed, without the override
  int spindle_direction = 0;   // 1: M3 (clockwise), -1: M4, 0: stopped
  bool mist = false;           // M7
  bool flood = false;          // M8
  std::uint32_t outputs = 0;   // M62-M65: bit n is P n
  int tool = 0;                // in the spindle (M6, once the change is done)
  int selected_tool = 0;       // T

  double commanded_rpm() const { return spindle_direction * spindle_rpm; }  // signed: M4 negative
  bool operator==(const MachineIo&) const = default;
};

// The I/O node's output byte (0x6200:01) for io.
std::uint8_t output_byte(const MachineIo& io, const IoSettings& settings);

// The spindle runs at the commanded speed (signed rpm) within the settings' tolerance (at least 1 rpm).
bool spindle_at_speed(double commanded_rpm, double actual_rpm, const SpindleSettings& settings);

// The spindle as the machine file describes it, for planning offline: it ramps to the commanded
// speed at accel_rpm_s.
class SpindleModel {
 public:
  explicit SpindleModel(const SpindleSettings& settings) : settings_(settings) {}
  // dt seconds towards commanded (signed rpm).
  void step(double commanded_rpm, double dt);
  double actual_rpm() const { return actual_; }

 private:
  SpindleSettings settings_;
  double actual_ = 0.0;
};

}  // namespace nurbsd::machine
