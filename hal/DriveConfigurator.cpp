#include "hal/DriveConfigurator.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <stdexcept>

#include "hal/CanOpenIds.hpp"

namespace nurbsd::hal {

namespace {

constexpr std::uint32_t pdo_invalid = 0x80000000;  // COB-ID bit 31: PDO does not exist / not valid
constexpr std::uint8_t synchronous_every_sync = 1;
constexpr std::int8_t mode_csp = 8;
constexpr std::uint32_t csp_supported = 1u << 7;   // 0x6502 bit 7
constexpr std::uint16_t device_profile_402 = 402;  // 0x1000 bits 0-15

// A mapping entry: index << 16 | sub << 8 | bit length.
constexpr std::uint32_t map(std::uint16_t index, std::uint8_t sub, std::uint8_t bits) {
  return std::uint32_t(index) << 16 | std::uint32_t(sub) << 8 | bits;
}

bool missing_object(const SdoError& e) {
  return e.kind() == SdoError::Kind::aborted_by_server &&
         (e.abort_code() == sdo_abort::no_object || e.abort_code() == sdo_abort::no_sub_index);
}

}  // namespace

std::vector<SdoWrite> drive_configuration(std::uint8_t node, const BusConfig& config) {
  const double period_us = 1e6 / config.cycle_hz;
  const auto cycle_us = std::uint32_t(period_us + 0.5);
  if (std::abs(period_us - cycle_us) > 1e-6)
    throw std::invalid_argument(fmt::format(
        "[cycle].hz = {:g}: the cycle period {:.3f} us is not a whole number of microseconds (0x1006)",
        config.cycle_hz, period_us));
  // 0x60C2: period = units * 10^index s.
  std::uint8_t units = 0;
  std::int8_t exponent = 0;
  if (cycle_us % 1000 == 0 && cycle_us / 1000 <= 255) {
    units = std::uint8_t(cycle_us / 1000), exponent = -3;
  } else if (cycle_us <= 255) {
    units = std::uint8_t(cycle_us), exponent = -6;
  } else if (cycle_us % 100 == 0 && cycle_us / 100 <= 255) {
    units = std::uint8_t(cycle_us / 100), exponent = -4;
  } else {
    throw std::invalid_argument(
        fmt::format("[cycle].hz = {:g}: period {} us cannot be written to 0x60C2", config.cycle_hz, cycle_us));
  }

  const std::uint32_t rpdo1 = cob::rpdo1_base + node, tpdo1 = cob::tpdo1_base + node;
  std::vector<SdoWrite> w;
  // PDOs 2-4 off so that the bus carries only what the load budget counted.
  for (std::uint8_t i = 1; i <= 3; ++i) {
    w.push_back({std::uint16_t(0x1400 + i), 1, 4, pdo_invalid | (0x200 + 0x100 * i + node), true});
    w.push_back({std::uint16_t(0x1800 + i), 1, 4, pdo_invalid | (0x180 + 0x100 * i + node), true});
  }
  // CiA 301 PDO mapping procedure: invalidate, clear the map, write entries, set the count, validate.
  w.push_back({0x1400, 1, 4, pdo_invalid | rpdo1, false});
  w.push_back({0x1600, 0, 1, 0, false});
  w.push_back({0x1600, 1, 4, map(0x6040, 0, 16), false});
  w.push_back({0x1600, 2, 4, map(0x607A, 0, 32), false});
  w.push_back({0x1600, 0, 1, 2, false});
  w.push_back({0x1400, 2, 1, synchronous_every_sync, false});
  w.push_back({0x1400, 1, 4, rpdo1, false});
  w.push_back({0x1800, 1, 4, pdo_invalid | tpdo1, false});
  w.push_back({0x1A00, 0, 1, 0, false});
  w.push_back({0x1A00, 1, 4, map(0x6041, 0, 16), false});
  w.push_back({0x1A00, 2, 4, map(0x6064, 0, 32), false});
  w.push_back({0x1A00, 0, 1, 2, false});
  w.push_back({0x1800, 2, 1, synchronous_every_sync, false});
  w.push_back({0x1800, 1, 4, tpdo1, false});
  w.push_back({0x1006, 0, 4, cycle_us, false});
  w.push_back({0x1017, 0, 2, config.heartbeat_ms, false});
  w.push_back({0x6060, 0, 1, std::uint8_t(mode_csp), false});
  w.push_back({0x60C2, 1, 1, units, false});
  w.push_back({0x60C2, 2, 1, std::uint8_t(exponent), false});
  w.push_back({0x6065, 0, 4, config.following_error_window, false});
  // What the drive does alone when the master dies (heartbeat lost) or faults it, CiA 301 / CiA 402.
  w.push_back({0x605A, 0, 2, std::uint16_t(config.quick_stop_option), true, "its quick stop is the drive's default"});
  w.push_back({0x605E, 0, 2, std::uint16_t(config.fault_reaction), true, "its fault reaction is the drive's default"});
  w.push_back({0x6007, 0, 2, std::uint16_t(config.abort_connection), true,
               "the drive takes its default action (often none) when it loses nurbsd"});
  w.push_back({0x1016, 1, 4, config.master_consumer_entry(), true,
               "the drive does NOT watch nurbsd's heartbeat: it keeps moving if nurbsd dies"});
  return w;
}

void DriveConfigurator::check_identity(std::uint8_t node) {
  const auto device_type = sdo_.upload_value<std::uint32_t>(node, 0x1000, 0);
  if ((device_type & 0xFFFF) != device_profile_402)
    throw std::runtime_error(fmt::format("node {}: device type 0x{:08X} (0x1000) is not a CiA 402 drive", node,
                                         device_type));
  try {
    const auto modes = sdo_.upload_value<std::uint32_t>(node, 0x6502, 0);
    if (!(modes & csp_supported))
      throw std::runtime_error(fmt::format(
          "node {}: supported drive modes 0x{:08X} (0x6502) lack cyclic synchronous position (bit 7)", node, modes));
  } catch (const SdoError& e) {
    if (!missing_object(e)) throw;
    spdlog::warn("node {}: no 0x6502 (supported drive modes); assuming CSP", node);
  }
  try {
    spdlog::info("node {}: {}", node, sdo_.upload_string(node, 0x1008, 0));
  } catch (const SdoError& e) {
    if (!missing_object(e)) throw;
  }
}

void download(SdoClient& sdo, std::uint8_t node, const std::vector<SdoWrite>& writes) {
  for (const auto& w : writes) {
    try {
      switch (w.size) {
        case 1: sdo.download_value<std::uint8_t>(node, w.index, w.sub, std::uint8_t(w.value)); break;
        case 2: sdo.download_value<std::uint16_t>(node, w.index, w.sub, std::uint16_t(w.value)); break;
        default: sdo.download_value<std::uint32_t>(node, w.index, w.sub, w.value); break;
      }
    } catch (const SdoError& e) {
      if (!(w.optional && missing_object(e))) throw;
      if (w.missing_means) spdlog::warn("node {}: no 0x{:04X}:{}: {}", node, w.index, w.sub, w.missing_means);
    }
  }
}

DriveFacts DriveConfigurator::configure(std::uint8_t node) {
  check_identity(node);
  DriveFacts facts;
  try {
    facts.max_velocity_counts_s = sdo_.upload_value<std::uint32_t>(node, 0x607F, 0);
  } catch (const SdoError& e) {
    if (!missing_object(e)) throw;
    spdlog::warn("node {}: no 0x607F (max profile velocity): its position actual is not checked for jumps", node);
  }
  download(sdo_, node, drive_configuration(node, config_));
  return facts;
}

}  // namespace nurbsd::hal
