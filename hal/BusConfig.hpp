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
// What a drive does when it loses the master (0x6007 abort connection option code, CiA 402).
enum class AbortConnection : std::int16_t { none = 0, fault = 1, disable_voltage = 2, quick_stop = 3 };
const char* to_string(AbortConnection reaction);

struct BusConfig {
  double cycle_hz = 1000;
  // How far the planning thread runs ahead of the loop ([cycle].planner_lead_ms); a planning thread
  // silent for as long has let the queue run dry, and faults the job.
  double planner_lead_ms = 40;
  std::uint32_t bitrate = 1'000'000;
  std::uint16_t heartbeat_ms = 100;             // producer time written to each drive's 0x1017
  std::uint32_t following_error_window = 1000;  // counts, written to 0x6065 and watched by the master
  // The master's own heartbeat, which every drive consumes (0x1016): when nurbsd dies or hangs, the
  // drives stop by themselves after master_heartbeat_timeout_ms, as abort_connection says.
  std::uint8_t master_node = 127;
  std::uint16_t master_heartbeat_ms = 50;
  std::uint16_t master_heartbeat_timeout_ms = 150;
  AbortConnection abort_connection = AbortConnection::quick_stop;  // 0x6007
  std::int16_t quick_stop_option = 2;   // 0x605A: 2 = quick-stop ramp, then Switch on disabled
  std::int16_t fault_reaction = 2;      // 0x605E: 2 = quick-stop ramp
  std::uint16_t tpdo_timeout_cycles = 20;  // cycles without a drive's TPDO before it faults the job ([bus].tpdo_timeout_ms)
  bool enable_at_start = false;         // enable the drives at start-up without an `enable` command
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
  // The consumer entry written to each drive's 0x1016 sub 1: node-ID in bits 16-23, time in ms.
  std::uint32_t master_consumer_entry() const {
    return std::uint32_t(master_node) << 16 | master_heartbeat_timeout_ms;
  }
};

// Throws std::runtime_error "FILE:LINE:COL: [bus].bitrate: expected ..." for a missing or bad key.
BusConfig read_bus_config(const toml::table& machine, std::string_view source_name);

}  // namespace nurbsd::hal
