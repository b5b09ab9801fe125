#pragma once
// Start-up configuration of one CiA 402 drive over SDO (drive in NMT Pre-operational): checks that it is
// a CSP-capable CiA 402 device, maps RPDO1/TPDO1 synchronously, disables the other PDOs, and writes the
// communication cycle, heartbeat, mode of operation, interpolation period and following error window,
// and what the drive does by itself when the master goes: its consumer of the master's heartbeat
// (0x1016), the abort connection option (0x6007), the quick stop option (0x605A) and the fault reaction
// (0x605E). With 0x1006 set, a drive that monitors SYNC also reacts to the SYNC stopping.
#include <cstdint>
#include <string>
#include <vector>

#include "hal/BusConfig.hpp"
#include "hal/SdoClient.hpp"

namespace nurbsd::hal {

// One SDO write of the configuration, in order.
struct SdoWrite {
  std::uint16_t index;
  std::uint8_t sub;
  std::uint8_t size;  // bytes: 1, 2 or 4
  std::uint32_t value;
  bool optional;      // the drive may not have the object (PDOs 2-4): "does not exist" is not an error
  // For an optional object that makes the drive stop by itself: logged as a warning when it is missing.
  const char* missing_means = nullptr;
};

// What start-up learnt about a drive.
struct DriveFacts {
  std::uint32_t max_velocity_counts_s = 0;  // 0x607F; 0: the drive has none
};

// The writes for `node` at the machine's cycle (throws std::invalid_argument when the cycle period is
// not a whole number of microseconds or too long for 0x60C2).
std::vector<SdoWrite> drive_configuration(std::uint8_t node, const BusConfig& config);

// Writes them in order; an optional object the device lacks is skipped. Throws SdoError.
void download(SdoClient& sdo, std::uint8_t node, const std::vector<SdoWrite>& writes);

class DriveConfigurator {
 public:
  DriveConfigurator(SdoClient& sdo, const BusConfig& config) : sdo_(sdo), config_(config) {}
  // Throws SdoError (aborts decoded) or std::runtime_error (not a CSP drive) naming the node.
  DriveFacts configure(std::uint8_t node);

 private:
  void check_identity(std::uint8_t node);
  SdoClient& sdo_;
  const BusConfig& config_;
};

}  // namespace nurbsd::hal
