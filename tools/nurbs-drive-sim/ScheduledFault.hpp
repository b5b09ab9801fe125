#pragma once
// A fault to inject into one simulated drive, from the command line: what, and after how many
// SYNC frames (0 = from power-on). The same faults can be set at run time over SDO through the
// manufacturer objects 0x2000..0x2003 (see FaultObjects.hpp).
#include <cstdint>
#include <string_view>

namespace nurbsd::drive_sim {

enum class FaultKind {
  stop_heartbeat,
  stop_sdo,
  emcy_fault,
  following_error,
  quick_stop,     // the drive leaves Operation enabled by itself, without a fault
  stop_tpdo,      // the drive stops sending TPDOs, its heartbeat goes on
  position_jump,  // the position actual jumps by value counts
  ignore_sync,    // the drive stops acting on SYNC (no motion step, no TPDO), its heartbeat goes on
};

struct ScheduledFault {
  FaultKind kind = FaultKind::stop_heartbeat;
  std::uint8_t node = 0;
  std::int64_t value = 1;     // EMCY code, or extra following error in counts
  std::uint64_t at_sync = 0;  // applied when the drive has seen this many SYNC frames
};

// Parses "NODE[@SYNC]" (stop_heartbeat, stop_sdo, quick_stop, stop_tpdo, ignore_sync) or
// "NODE:VALUE[@SYNC]" (emcy_fault, following_error, position_jump; VALUE decimal or 0x hex). Throws std::invalid_argument naming the problem.
ScheduledFault parse_scheduled_fault(FaultKind kind, std::string_view text);
const char* to_string(FaultKind kind);

}  // namespace nurbsd::drive_sim
