#pragma once
// Non-real-time bring-up of the drives before the real-time loop starts: bus load check, NMT reset
// communication, boot-up of every node, SDO configuration of each drive, NMT start, first heartbeats.
#include <chrono>
#include <vector>

#include "hal/BusConfig.hpp"
#include "hal/BusLoad.hpp"
#include "hal/CanBus.hpp"

namespace nurbsd::hal {

struct StartupOptions {
  std::chrono::milliseconds boot_timeout{5000};
  std::chrono::milliseconds sdo_timeout{500};
};

// Throws std::runtime_error above 100 % (with the cycle rate or bitrate that fits); logs a warning above 70 %.
BusLoad check_bus_load(const BusConfig& config);

struct BroughtUp {
  // Each node's first Operational heartbeat, for CanOpenMaster::seed_heartbeats (so that the heartbeat
  // deadline counts from it).
  std::vector<CanFrame> heartbeats;
  // `config` with what the drives reported (their velocity limits), for the CanOpenMaster.
  BusConfig config;
};

// Throws (naming the node and the step) when a drive is missing, refuses its configuration or does not
// reach NMT Operational.
BroughtUp bring_up_drives(CanBus& bus, const BusConfig& config, const StartupOptions& options = {});

}  // namespace nurbsd::hal
