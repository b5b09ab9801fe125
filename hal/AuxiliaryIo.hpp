#pragma once
// What the machine has beside its axes, exchanged every cycle like the joints (JointIo): the
// spindle's speed and the digital outputs (coolant, M62-M65) as the controller commands them, and
// what the spindle drive reports. Loop thread only; the master publishes a copy for other threads.
#include <cstdint>

namespace nurbsd::hal {

struct AuxiliaryIo {
  // Commanded by the controller this cycle (holds the last command on entry).
  double spindle_rpm = 0.0;  // signed: + clockwise (M3), - counter-clockwise (M4), the override applied
  std::uint8_t outputs = 0;  // the I/O node's output byte (0x6200:01)
  // Reported by the hardware.
  double spindle_actual_rpm = 0.0;
  bool spindle_enabled = false;  // the spindle drive is in Operation enabled
};

}  // namespace nurbsd::hal
