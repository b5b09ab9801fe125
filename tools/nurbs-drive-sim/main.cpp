// nurbs-drive-sim: simulated CiA 402 servo drives on a CAN bus, one per node-ID, and CiA 401 digital
// I/O modules beside them.
#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "tools/nurbs-drive-sim/DriveDictionary.hpp"
#include "tools/nurbs-drive-sim/DriveSimulator.hpp"
#include "tools/nurbs-drive-sim/EdsWriter.hpp"
#include "tools/nurbs-drive-sim/NodeSet.hpp"
#include "hal/CanBusSpec.hpp"

namespace {
std::atomic<bool> g_stop{false};
void request_stop(int) { g_stop.store(true); }

// A simulator process alone on a fresh in-process segment would talk to nobody: only real interfaces.
std::shared_ptr<nurbsd::hal::CanBus> open_bus(const std::string& spec) {
  if (spec.rfind("socketcan:", 0) != 0)
    throw std::invalid_argument("--bus: expected socketcan:INTERFACE (e.g. socketcan:vcan0), got '" + spec + "'");
  return nurbsd::hal::open_can_bus(spec).bus;
}
}  // namespace

namespace {
// NODE:COUNTS, one per node of `nodes`.
std::map<std::uint8_t, std::int32_t> parse_switches(const std::vector<std::string>& texts,
                                                    const std::vector<std::uint8_t>& nodes) {
  std::map<std::uint8_t, std::int32_t> out;
  for (const std::string& text : texts) {
    const auto colon = text.find(':');
    std::size_t used = 0, used_counts = 0;
    long node = -1;
    long long counts = 0;
    try {
      node = std::stol(text.substr(0, colon), &used);
      counts = colon == std::string::npos ? 0 : std::stoll(text.substr(colon + 1), &used_counts);
    } catch (const std::exception&) {
      node = -1;  // refused below
    }
    if (colon == std::string::npos || used != colon || used_counts != text.size() - colon - 1 || node < 1 ||
        node > 127 || counts < INT32_MIN || counts > INT32_MAX)
      throw std::invalid_argument("'" + text + "': expected NODE:COUNTS (a limit switch's motor position)");
    if (!std::binary_search(nodes.begin(), nodes.end(), std::uint8_t(node)))
      throw std::invalid_argument("a limit switch names node " + std::to_string(node) + ", which --nodes does not");
    out[std::uint8_t(node)] = std::int32_t(counts);
  }
  return out;
}
}  // namespace

int main(int argc, char** argv) {
  using namespace nurbsd::drive_sim;
  CLI::App app{"Simulated CiA 402 servo drives (CSP) on a CAN bus: NMT, SDO, PDO on SYNC, EMCY, heartbeat"};
  std::string bus_spec;
  std::string nodes_text = "1";
  std::string record_path;
  std::string eds_path, io_eds_path, io_nodes_text;
  double duration_s = 0;
  DriveSettings defaults;
  std::vector<std::string> stop_heartbeat, stop_sdo, emcy_fault, following_error, quick_stop, stop_tpdo, jump,
      ignore_sync;
  app.add_option("--bus", bus_spec, "CAN bus: socketcan:INTERFACE");
  app.add_option("--nodes", nodes_text, "node-IDs to simulate, e.g. 1-6 or 1,3,5")->capture_default_str();
  app.add_option("--record", record_path, "CSV file of every target position received and the drives' events (a spindle's target_velocity, an I/O node's outputs)");
  app.add_option("--io-nodes", io_nodes_text, "node-IDs of CiA 401 digital I/O modules to simulate, e.g. 6");
  app.add_option("--write-eds", eds_path, "write the drive's EDS file and exit");
  app.add_option("--write-io-eds", io_eds_path, "write the I/O module's EDS file and exit");
  app.add_option("--duration", duration_s, "seconds to run, 0 = until SIGINT/SIGTERM")->check(CLI::NonNegativeNumber);
  app.add_option("--position-gain", defaults.position_gain_per_s, "position loop gain, 1/s")
      ->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--max-velocity", defaults.max_velocity, "power-on 0x607F, counts/s")
      ->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--max-acceleration", defaults.max_acceleration, "power-on 0x60C5, counts/s^2")
      ->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--stop-heartbeat", stop_heartbeat, "NODE[@SYNC]: the node stops its heartbeat");
  app.add_option("--stop-sdo", stop_sdo, "NODE[@SYNC]: the node stops answering SDO");
  app.add_option("--fault", emcy_fault, "NODE:EMCY_CODE[@SYNC]: the node goes to fault with this EMCY code");
  app.add_option("--following-error", following_error, "NODE:COUNTS[@SYNC]: the node lags by COUNTS more");
  app.add_option("--quick-stop", quick_stop,
                 "NODE[@SYNC]: the node quick-stops by itself (its own input, STO): leaves Operation enabled, no fault");
  app.add_option("--stop-tpdo", stop_tpdo, "NODE[@SYNC]: the node stops sending TPDOs, its heartbeat goes on");
  app.add_option("--jump-position", jump, "NODE:COUNTS[@SYNC]: the node's position actual jumps by COUNTS");
  app.add_option("--ignore-sync", ignore_sync,
                 "NODE[@SYNC]: the node stops acting on SYNC (no motion step, no TPDO), its heartbeat goes on");
  app.add_option("--sync-loss-cycles", defaults.sync_loss_cycles,
                 "SYNC monitoring: a gap of more than this many 0x1006 periods is a SYNC loss (0x6007 reaction); "
                 "0 = off")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  std::vector<std::string> negative_switch, positive_switch;
  app.add_option("--negative-limit-switch", negative_switch,
                 "NODE:COUNTS: the node's negative limit switch closes at and below this motor position (homing method 17)");
  app.add_option("--positive-limit-switch", positive_switch,
                 "NODE:COUNTS: the node's positive limit switch closes at and above this motor position (homing method 18)");
  CLI11_PARSE(app, argc, argv);

  try {
    if (!eds_path.empty() || !io_eds_path.empty()) {
      // The dictionary is all that is needed: the drive is never powered on.
      struct NullBus final : nurbsd::hal::CanBus {
        bool send(const nurbsd::hal::CanFrame&) override { return true; }
        bool receive(nurbsd::hal::CanFrame&) override { return false; }
        bool wait_readable(std::int64_t) override { return false; }
        nurbsd::hal::BusState state() const override { return nurbsd::hal::BusState::active; }
        std::string name() const override { return "none"; }
      } null_bus;
      if (!eds_path.empty()) {
        SimulatedDrive drive(DriveSettings{}, null_bus, nullptr);
        std::ofstream out(eds_path);
        write_eds(out, drive.dictionary());
        if (!out) throw std::runtime_error("cannot write " + eds_path);
      }
      if (!io_eds_path.empty()) {
        SimulatedIoNode io(1, null_bus, nullptr);
        std::ofstream out(io_eds_path);
        write_eds(out, io.dictionary(), io_eds_device());
        if (!out) throw std::runtime_error("cannot write " + io_eds_path);
      }
      return 0;
    }
    if (bus_spec.empty()) throw std::invalid_argument("--bus is required (e.g. --bus socketcan:vcan0)");

    std::vector<ScheduledFault> faults;
    auto add_faults = [&faults](FaultKind kind, const std::vector<std::string>& texts) {
      for (const auto& text : texts) faults.push_back(parse_scheduled_fault(kind, text));
    };
    add_faults(FaultKind::stop_heartbeat, stop_heartbeat);
    add_faults(FaultKind::stop_sdo, stop_sdo);
    add_faults(FaultKind::emcy_fault, emcy_fault);
    add_faults(FaultKind::following_error, following_error);
    add_faults(FaultKind::quick_stop, quick_stop);
    add_faults(FaultKind::stop_tpdo, stop_tpdo);
    add_faults(FaultKind::position_jump, jump);
    add_faults(FaultKind::ignore_sync, ignore_sync);

    const std::vector<std::uint8_t> nodes = parse_node_set(nodes_text);
    const auto negative = parse_switches(negative_switch, nodes), positive = parse_switches(positive_switch, nodes);
    const std::vector<std::uint8_t> io_nodes = io_nodes_text.empty() ? std::vector<std::uint8_t>{}
                                                                      : parse_node_set(io_nodes_text);
    for (std::uint8_t io : io_nodes)
      if (std::binary_search(nodes.begin(), nodes.end(), io))
        throw std::invalid_argument("--io-nodes: node " + std::to_string(io) + " is a drive of --nodes already");
    std::vector<DriveSettings> drives;
    for (std::uint8_t node : nodes) {
      DriveSettings settings = defaults;
      settings.node_id = node;
      if (const auto at = negative.find(node); at != negative.end()) settings.negative_limit_switch = at->second;
      if (const auto at = positive.find(node); at != positive.end()) settings.positive_limit_switch = at->second;
      for (const ScheduledFault& fault : faults)
        if (fault.node == node) settings.faults.push_back(fault);
      drives.push_back(settings);
    }
    for (const ScheduledFault& fault : faults) {
      if (!std::binary_search(nodes.begin(), nodes.end(), fault.node))
        throw std::invalid_argument("a fault names node " + std::to_string(fault.node) + ", which --nodes does not");
    }

    const std::shared_ptr<nurbsd::hal::CanBus> bus = open_bus(bus_spec);
    std::optional<DriveRecorder> recorder;
    if (!record_path.empty()) recorder.emplace(record_path);
    DriveSimulator simulator(*bus, drives, recorder ? &*recorder : nullptr, io_nodes);

    std::signal(SIGINT, request_stop);
    std::signal(SIGTERM, request_stop);
    spdlog::info("nurbs-drive-sim: {} drive(s), nodes {}{}{}, on {}", drives.size(), nodes_text,
                 io_nodes.empty() ? "" : ", I/O nodes ", io_nodes_text, bus->name());
    const std::int64_t start = DriveSimulator::monotonic_ns();
    const std::int64_t end = duration_s > 0 ? start + std::int64_t(duration_s * 1e9) : INT64_MAX;
    simulator.power_on(start);
    while (!g_stop.load() && DriveSimulator::monotonic_ns() < end) simulator.poll();
    for (std::size_t i = 0; i < simulator.size(); ++i) {
      const SimulatedDrive& drive = simulator.drive(i);
      spdlog::info("node {}: {} SYNC frames, state {}, position {}", drive.node_id(), drive.sync_count(),
                   to_string(drive.state()), drive.dictionary().get(object::position_actual_value, 0));
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "nurbs-drive-sim: %s\n", e.what());
    return 2;
  }
}
