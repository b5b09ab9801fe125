#pragma once
// Start-up configuration over SDO of the machine's nodes beside its axes: the spindle drive (CiA 402
// in profile velocity mode) and the digital I/O node (CiA 401), in NMT Pre-operational. The spindle
// gets the axes' PDO layout and cycle with the velocity objects in place of the position ones, and its
// ramps; the I/O node takes its output byte 0x6200:01 in an asynchronous RPDO1.
#include <vector>

#include "hal/BusConfig.hpp"
#include "hal/DriveConfigurator.hpp"
#include "hal/SdoClient.hpp"

namespace nurbsd::hal {

std::vector<SdoWrite> spindle_configuration(const SpindleMapping& spindle, const BusConfig& config);
std::vector<SdoWrite> io_node_configuration(const IoNodeMapping& io, const BusConfig& config);

// Throw SdoError, or std::runtime_error naming the node when it is not the device the machine file says.
void configure_spindle(SdoClient& sdo, const SpindleMapping& spindle, const BusConfig& config);
void configure_io_node(SdoClient& sdo, const IoNodeMapping& io, const BusConfig& config);

}  // namespace nurbsd::hal
