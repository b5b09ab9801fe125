#pragma once
// One interpolation cycle's setpoint as the planning thread hands it to the real-time loop:
// plain data, copied through the SPSC queue.
#include <array>
#include <cstdint>

#include "kinematics/JointSpace.hpp"

namespace nurbsd::daemon {

struct MotionSetpoint {
  std::uint32_t job = 0;             // the job it belongs to; the loop drops those of other jobs
  std::array<double, 3> machine{};   // mm, machine coordinates: what the kinematics invert
  std::array<double, 3> program{};   // mm, the block's program coordinates (status)
  double s = 0.0;                    // path length from the job's start, mm
  double v = 0.0;                    // path speed, mm/s
  // Tool orientation (w, x, y, z) of a move that carries one; has_orientation false: the machine's fixed one.
  std::array<double, 4> orientation{1.0, 0.0, 0.0, 0.0};
  bool has_orientation = false;
  // A joint move's (KRL PTP) joint targets, rad / mm, taken as they are; 0 joints: invert `machine`.
  std::array<double, kinematics::kMaxJoints> joints{};
  std::int32_t joint_count = 0;
  std::int32_t line = 0;             // source line
  // The machine codes in force at this setpoint: the spindle's speed (rpm, signed: M4 negative, the
  // override applied) and the I/O node's output byte (coolant, M62-M65).
  double spindle_rpm = 0.0;
  std::uint8_t outputs = 0;
  bool at_stop = false;  // made while the motion stands at a stop of the program (M0, M6, the spindle's wait)
  bool last = false;                 // the job's end: at rest, nothing follows
};

}  // namespace nurbsd::daemon
