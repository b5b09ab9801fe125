#pragma once
// Homing mode (6) of the simulated drive, CiA 402-2 §8.4.3 (IEC 61800-7-201): started by a rising
// edge of controlword bit 4 in Operation enabled, reported in statusword bits 10 (target reached),
// 12 (homing attained) and 13 (homing error). Methods: 17 / 18 (negative / positive limit switch:
// search at 0x6099:1 until the switch closes, back off at 0x6099:2 to its edge, which becomes the
// home offset 0x607C), 35 / 37 (the current position becomes the home offset). Positions in the
// motor's own counts; the drive reports motor + shift() from then on.
#include <cstdint>
#include <optional>

namespace nurbsd::drive_sim {

struct HomingParameters {
  std::int64_t method = 0;      // 0x6098
  double search_speed = 0;      // 0x6099:1, counts/s
  double zero_speed = 0;        // 0x6099:2, counts/s
  double acceleration = 0;      // 0x609A, counts/s^2
  double home_offset = 0;       // 0x607C, counts: what the home position reads after homing
};

// Where the simulated switches close, in motor counts: at and below `negative`, at and above `positive`.
struct LimitSwitches {
  std::optional<double> negative;
  std::optional<double> positive;
};

class HomingProcedure {
 public:
  static bool supported(std::int64_t method) { return method == 17 || method == 18 || method == 35 || method == 37; }

  // The drive entered homing mode, or stopped homing: it holds where the motor stands.
  void hold(double motor_position);
  // Controlword bit 4 rose in Operation enabled.
  void start(const HomingParameters& parameters, double motor_position, const LimitSwitches& switches);
  // Controlword bit 4 fell (or the mode changed) before the end: the axis stops, nothing is homed.
  void interrupt();
  // One cycle of dt seconds: the position (motor counts) the position loop follows.
  double step(double dt, double motor_position, const LimitSwitches& switches);

  // Bits 10, 12 and 13 of the statusword in homing mode.
  std::uint16_t status_bits() const;
  double shift() const { return shift_; }

 private:
  enum class Phase { not_started, interrupted, searching, backing_off, attained, done, failed };
  void ramp(double wanted, double dt);
  void fail() { phase_ = Phase::failed; }

  Phase phase_ = Phase::not_started;
  HomingParameters parameters_;
  double demand_ = 0;    // motor counts
  double velocity_ = 0;  // of the demand, counts/s
  double shift_ = 0;     // reported - motor
};

}  // namespace nurbsd::drive_sim
