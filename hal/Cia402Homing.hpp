#pragma once
// Homing of CiA 402 drives while the real-time loop runs (CiA 402-2 homing mode, 0x6060 = 6): for the
// drives of one step (those homed together: a gantry's two Y motors), over SDO beside the loop
// (CanOpenMaster::sdo_bus): method 0x6098, speeds 0x6099, acceleration 0x609A and home offset 0x607C,
// mode 6, then controlword bit 4 through the loop's RPDOs (CanOpenMaster::request_homing) until the
// statusword (0x6041, read over SDO) says homing attained and target reached (bits 12 and 10), or
// homing error (bit 13); then back to cyclic synchronous position (mode 8). Blocking: never on the
// real-time path. An absolute encoder needs none of it: its position is the machine's already.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "hal/CanOpenMaster.hpp"

namespace nurbsd::hal {

// Statusword bits 13, 12 and 10 in homing mode (CiA 402-2 table "Definition of bit 10, bit 12, bit 13").
enum class HomingStatus { in_progress, interrupted, attained, completed, error_moving, error_stopped };
HomingStatus homing_status(std::uint16_t statusword);
const char* to_string(HomingStatus status);

// One drive's homing, in drive counts.
struct DriveHoming {
  std::size_t drive = 0;            // index in the BusConfig's drives
  std::int8_t method = 37;          // 0x6098
  std::uint32_t search_speed = 0;   // 0x6099:1, counts/s
  std::uint32_t zero_speed = 0;     // 0x6099:2, counts/s
  std::uint32_t acceleration = 0;   // 0x609A, counts/s^2
  std::int32_t home_offset = 0;     // 0x607C: the position the home point gets
};

class Cia402Homing {
 public:
  struct Options {
    std::chrono::milliseconds timeout{60000};      // one step from start to homing attained
    std::chrono::milliseconds mode_timeout{1000};  // a mode change to show in 0x6061
    std::chrono::milliseconds poll{5};             // statusword polling
  };
  // The drives must be in Operation enabled (the loop holding them) before home().
  Cia402Homing(CanOpenMaster& master, const BusConfig& config, Options options);
  Cia402Homing(CanOpenMaster& master, const BusConfig& config) : Cia402Homing(master, config, Options{}) {}

  // Homes the drives of one step together. Throws std::runtime_error naming the node and why (homing
  // error, interrupted, time-out, SDO abort, a fault of the loop, `cancel`); the drives are back in
  // mode 8 with the loop holding them either way, where the drives could be reached.
  void home(const std::vector<DriveHoming>& step, const std::atomic<bool>* cancel = nullptr);

 private:
  void configure(const DriveHoming& d);
  void set_mode(const std::vector<DriveHoming>& step, std::int8_t mode);
  void wait_homed(const std::vector<DriveHoming>& step, const std::atomic<bool>* cancel);
  // A homing stopped half-way (bit 4 fell): its drives ramp down before the mode changes.
  void wait_at_rest(const std::vector<DriveHoming>& step);
  std::uint8_t node(const DriveHoming& d) const { return config_.drives[d.drive].node; }

  CanOpenMaster& master_;
  const BusConfig& config_;
  Options options_;
};

}  // namespace nurbsd::hal
