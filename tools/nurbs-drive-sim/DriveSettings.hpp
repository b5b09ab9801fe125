#pragma once
// Power-on settings of one simulated drive; the dictionary defaults that a master may change.
#include <cstdint>
#include <vector>

#include "tools/nurbs-drive-sim/ScheduledFault.hpp"

namespace nurbsd::drive_sim {

struct DriveSettings {
  std::uint8_t node_id = 1;
  std::int32_t initial_position = 0;          // counts
  double position_gain_per_s = 200.0;         // the position loop's proportional gain
  std::uint32_t max_velocity = 1'000'000;     // 0x607F, counts/s
  std::uint32_t max_acceleration = 20'000'000;  // 0x60C5, counts/s^2
  // SYNC monitoring: a gap longer than this many communication cycles (0x1006) after the first SYNC is
  // a SYNC loss (EMCY 0x8100, then the 0x6007 reaction). 0: not monitored (CiA 301 leaves it optional).
  double sync_loss_cycles = 0;
  std::vector<ScheduledFault> faults;         // those of this node
};

}  // namespace nurbsd::drive_sim
