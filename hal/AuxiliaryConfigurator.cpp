#include "hal/AuxiliaryConfigurator.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "hal/CanOpenIds.hpp"

namespace nurbsd::hal {

namespace {

constexpr std::uint32_t pdo_invalid = 0x80000000;
constexpr std::uint8_t asynchronous = 255;  // acts on reception (CiA 301 transmission type)
constexpr std::uint8_t mode_profile_velocity = 3;
constexpr std::uint32_t pv_supported = 1u << 2;  // 0x6502 bit 2

constexpr std::uint32_t map(std::uint16_t index, std::uint8_t sub, std::uint8_t bits) {
  return std::uint32_t(index) << 16 | std::uint32_t(sub) << 8 | bits;
}

std::uint32_t velocity_units(double rpm_or_rpm_s, double counts_per_rpm) {
  return std::uint32_t(std::lround(std::min(rpm_or_rpm_s * counts_per_rpm, double(0x7FFFFFFF))));
}

}  // namespace

std::vector<SdoWrite> spindle_configuration(const SpindleMapping& spindle, const BusConfig& config) {
  // The axes' configuration (PDOs, cycle, heartbeat, interpolation period), velocity for position.
  std::vector<SdoWrite> w;
  for (SdoWrite write : drive_configuration(spindle.node, config)) {
    if (write.index == 0x1600 && write.value == map(0x607A, 0, 32)) write.value = map(0x60FF, 0, 32);
    if (write.index == 0x1A00 && write.value == map(0x6064, 0, 32)) write.value = map(0x606C, 0, 32);
    if (write.index == 0x6060) write.value = mode_profile_velocity;
    if (write.index == 0x6065) continue;  // no position to follow
    if (write.index == 0x1800 && write.sub == 2) write.value = std::uint32_t(config.spindle_pdo_cycles());
    w.push_back(write);
  }
  const std::uint32_t ramp = velocity_units(spindle.accel_rpm_s, spindle.counts_per_rpm);
  w.push_back({0x607F, 0, 4, velocity_units(spindle.max_rpm, spindle.counts_per_rpm), false});
  w.push_back({0x6083, 0, 4, ramp, false});  // profile acceleration
  w.push_back({0x6084, 0, 4, ramp, false});  // profile deceleration
  w.push_back({0x6085, 0, 4, ramp, false});  // quick stop deceleration
  w.push_back({0x60FF, 0, 4, 0, false});     // standing until commanded
  return w;
}

std::vector<SdoWrite> io_node_configuration(const IoNodeMapping& io, const BusConfig& config) {
  const std::uint32_t rpdo1 = cob::rpdo1_base + io.node;
  std::vector<SdoWrite> w;
  for (std::uint8_t i = 1; i <= 3; ++i) {
    w.push_back({std::uint16_t(0x1400 + i), 1, 4, pdo_invalid | (0x200 + 0x100 * i + io.node), true});
    w.push_back({std::uint16_t(0x1800 + i), 1, 4, pdo_invalid | (0x180 + 0x100 * i + io.node), true});
  }
  // Inputs are read over SDO when needed: no TPDO on the cyclic bus.
  w.push_back({0x1800, 1, 4, pdo_invalid | (cob::tpdo1_base + io.node), true});
  w.push_back({0x1400, 1, 4, pdo_invalid | rpdo1, false});
  w.push_back({0x1600, 0, 1, 0, false});
  w.push_back({0x1600, 1, 4, map(0x6200, 1, 8), false});
  w.push_back({0x1600, 0, 1, 1, false});
  w.push_back({0x1400, 2, 1, asynchronous, false});
  w.push_back({0x1400, 1, 4, rpdo1, false});
  w.push_back({0x1017, 0, 2, config.heartbeat_ms, false});
  w.push_back({0x6200, 1, 1, 0, false});  // every output off until commanded
  return w;
}

void configure_spindle(SdoClient& sdo, const SpindleMapping& spindle, const BusConfig& config) {
  const std::uint8_t node = spindle.node;
  const auto device_type = sdo.upload_value<std::uint32_t>(node, 0x1000, 0);
  if ((device_type & 0xFFFF) != 402)
    throw std::runtime_error(
        fmt::format("spindle node {}: device type 0x{:08X} (0x1000) is not a CiA 402 drive", node, device_type));
  const auto modes = sdo.upload_value<std::uint32_t>(node, 0x6502, 0);
  if (!(modes & pv_supported))
    throw std::runtime_error(fmt::format(
        "spindle node {}: supported drive modes 0x{:08X} (0x6502) lack profile velocity (bit 2)", node, modes));
  download(sdo, node, spindle_configuration(spindle, config));
  const auto mode = sdo.upload_value<std::int8_t>(node, 0x6061, 0);
  if (mode != mode_profile_velocity)
    throw std::runtime_error(fmt::format("spindle node {}: mode of operation display (0x6061) is {}, not 3", node, mode));
}

void configure_io_node(SdoClient& sdo, const IoNodeMapping& io, const BusConfig& config) {
  const auto device_type = sdo.upload_value<std::uint32_t>(io.node, 0x1000, 0);
  if ((device_type & 0xFFFF) != 401 || !(device_type & 0x20000))
    throw std::runtime_error(fmt::format(
        "I/O node {}: device type 0x{:08X} (0x1000) is not a CiA 401 device with digital outputs", io.node, device_type));
  download(sdo, io.node, io_node_configuration(io, config));
}

}  // namespace nurbsd::hal
