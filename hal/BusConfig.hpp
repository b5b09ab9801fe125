#pragma once
// The hal/ sections of a machine file: [cycle], [bus] and [[drives]] (joint names from [[joints]]), and
// the nodes beside the axes: the spindle drive ([spindle]) and the digital I/O node ([io]).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "hal/DriveMapping.hpp"

namespace nurbsd::hal {

// [spindle]: a CiA 402 drive in profile velocity mode.
struct SpindleMapping {
  std::uint8_t node = 0;
  double counts_per_rpm = 1.0;  // velocity units of 0x60FF / 0x606C per rpm
  double max_rpm = 0.0;         // commands beyond are limited to it (programs beyond are refused at load)
  double accel_rpm_s = 0.0;     // written to the drive's ramps (0x6083, 0x6084, 0x6085)
};

// [io]: a CiA 401 digital I/O node; its output byte 0x6200:01 carries coolant and M62-M65 outputs.
struct IoNodeMapping {
  std::uint8_t node = 0;
};

struct BusConfig {
  double cycle_hz = 1000;
  std::uint32_t bitrate = 1'000'000;
  std::uint16_t heartbeat_ms = 100;             // producer time written to each drive's 0x1017
  std::uint32_t following_error_window = 1000;  // counts, written to 0x6065 and watched by the master
  std::vector<std::string> joints;              // [[joints]] names, in order
  std::vector<DriveMapping> drives;
  std::optional<SpindleMapping> spindle;
  std::optional<IoNodeMapping> io;

  // Every node on the bus: the drives, then the spindle, then the I/O node.
  std::vector<std::uint8_t> nodes() const;
  std::int64_t cycle_ns() const { return std::int64_t(1e9 / cycle_hz + 0.5); }
  // The spindle's PDOs go every this many cycles (about 20 ms: a speed needs no faster loop, and the
  // axes keep the bus); the I/O node's outputs on change and every io_refresh_cycles.
  int spindle_pdo_cycles() const { return std::max(1, std::min(240, int(std::ceil(cycle_hz * 0.020 - 1e-9)))); }
  static constexpr int io_refresh_cycles = 100;
  // Heartbeat consumer time: 1.5 producer times, the usual margin for one late heartbeat.
  std::int64_t heartbeat_timeout_ns() const { return std::int64_t(heartbeat_ms) * 1'500'000; }
};

// Throws std::runtime_error "FILE:LINE:COL: [bus].bitrate: expected ..." for a missing or bad key.
BusConfig read_bus_config(const toml::table& machine, std::string_view source_name);

}  // namespace nurbsd::hal
