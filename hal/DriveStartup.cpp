#include "hal/DriveStartup.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include <stdexcept>

#include "hal/AuxiliaryConfigurator.hpp"
#include "hal/Deadline.hpp"
#include "hal/DriveConfigurator.hpp"
#include "hal/NmtMaster.hpp"
#include "hal/SdoClient.hpp"

namespace nurbsd::hal {

namespace {

BusLoadInput load_input(const BusConfig& c) {
  BusLoadInput in{c.bitrate, c.cycle_hz, int(c.drives.size()), c.heartbeat_ms};
  if (c.spindle) {
    ++in.auxiliary_nodes;
    in.auxiliary_bits_per_cycle += 2.0 * can_frame_bits(6) / c.spindle_pdo_cycles();
  }
  if (c.io) {
    ++in.auxiliary_nodes;
    in.auxiliary_bits_per_cycle += double(can_frame_bits(1)) / BusConfig::io_refresh_cycles;
  }
  return in;
}

// After NMT start every node's heartbeat must say Operational within one consumer time.
std::vector<CanFrame> wait_operational(CanBus& bus, const BusConfig& config) {
  auto missing = config.nodes();
  std::vector<CanFrame> heard;
  const Deadline deadline(std::chrono::nanoseconds(config.heartbeat_timeout_ns()));
  CanFrame frame;
  while (!missing.empty()) {
    while (bus.receive(frame)) {
      const auto hb = decode_heartbeat(frame);
      if (!hb || hb->state != NmtState::operational) continue;
      if (std::erase(missing, hb->node)) heard.push_back(frame);
    }
    if (missing.empty()) break;
    if (deadline.expired())
      throw std::runtime_error(fmt::format("{}: node(s) {} sent no Operational heartbeat within {} ms after NMT start",
                                           bus.name(), fmt::join(missing, ", "),
                                           config.heartbeat_timeout_ns() / 1'000'000));
    bus.wait_readable(deadline.remaining_ns());
  }
  return heard;
}

}  // namespace

BusLoad check_bus_load(const BusConfig& config) {
  const auto in = load_input(config);
  const auto load = compute_bus_load(in);
  const auto text = describe(load, in);
  if (load.verdict == BusLoad::Verdict::refuse) throw std::runtime_error(text + ": refused");
  if (load.verdict == BusLoad::Verdict::warn)
    spdlog::warn("{}: above {:.0f} %, late frames will jitter the cycle", text, 100 * bus_load_warn);
  else
    spdlog::info("{}", text);
  return load;
}

BroughtUp bring_up_drives(CanBus& bus, const BusConfig& config, const StartupOptions& options) {
  check_bus_load(config);
  const auto nodes = config.nodes();
  NmtMaster nmt(bus);
  nmt.reset_communication(0);
  nmt.wait_boot_up(nodes, options.boot_timeout);
  spdlog::info("{}: boot-up from node(s) {}", bus.name(), fmt::join(nodes, ", "));

  SdoClient sdo(bus, options.sdo_timeout);
  DriveConfigurator configurator(sdo, config);
  BroughtUp up{{}, config};
  for (auto& drive : up.config.drives) {
    drive.max_velocity_counts_s = configurator.configure(drive.node).max_velocity_counts_s;
    spdlog::info("node {}: configured for CSP at {:g} Hz; on losing nurbsd's heartbeat (node {}, {} ms): {}",
                 drive.node, config.cycle_hz, config.master_node, config.master_heartbeat_timeout_ms,
                 to_string(config.abort_connection));
  }
  if (config.spindle) {
    configure_spindle(sdo, *config.spindle, config);
    spdlog::info("node {}: spindle configured for profile velocity, up to {:g} rpm", config.spindle->node,
                 config.spindle->max_rpm);
  }
  if (config.io) {
    configure_io_node(sdo, *config.io, config);
    spdlog::info("node {}: digital I/O configured", config.io->node);
  }
  nmt.start(0);
  up.heartbeats = wait_operational(bus, config);
  return up;
}

}  // namespace nurbsd::hal
