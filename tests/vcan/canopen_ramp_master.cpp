// nurbsd's CANopen master on a real CAN interface for the vcan tests: brings the machine file's drives
// up over SDO/NMT, enables them, ramps every joint by --ramp units over --ramp-cycles once all are
// enabled, holds, and stops after --cycles. Prints what happened; exit 1 on a fault or no enable.
// --trace FILE writes the joint targets of every cycle run, so that a test can compare each RPDO with them.
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <toml++/toml.h>

#include <cstdio>
#include <vector>

#include "hal/CanBusSpec.hpp"
#include "hal/CanOpenMaster.hpp"
#include "hal/DriveStartup.hpp"
#include "hal/RealtimeLoop.hpp"

namespace {

using namespace nurbsd::hal;

class Ramp final : public CycleCallback {
 public:
  // trace_rows: cycles to keep in the trace (reserved here: the loop does not allocate).
  Ramp(std::size_t joints, double distance, std::int64_t cycles, std::size_t trace_rows)
      : start_(joints), distance_(distance), cycles_(cycles) {
    trace_.reserve(trace_rows * (joints + 2));
  }
  void update(const CycleContext& c, JointIo& io) noexcept override {
    ramp(c, io);
    if (trace_.size() + start_.size() + 2 > trace_.capacity()) return;
    trace_.push_back(double(c.cycle));
    trace_.push_back(io.enabled ? 1.0 : 0.0);
    for (double t : io.target) trace_.push_back(t);
  }
  std::int64_t enabled_at() const { return enabled_at_; }
  const std::vector<double>& start() const { return start_; }
  // One line per cycle run (the n-th line: the targets sent after the n-th SYNC): cycle,enabled,targets...
  void write_trace(std::FILE* out) const {
    const std::size_t row = start_.size() + 2;
    for (std::size_t i = 0; i + row <= trace_.size(); i += row) {
      fmt::print(out, "{},{}", std::int64_t(trace_[i]), int(trace_[i + 1]));
      for (std::size_t j = 2; j < row; ++j) fmt::print(out, ",{:.17g}", trace_[i + j]);
      fmt::print(out, "\n");
    }
  }

 private:
  void ramp(const CycleContext& c, JointIo& io) {
    if (!io.enabled) return;
    if (enabled_at_ < 0) {
      enabled_at_ = c.cycle;
      for (std::size_t j = 0; j < start_.size(); ++j) start_[j] = io.actual[j];
    }
    const double s = std::min<double>(1.0, double(c.cycle - enabled_at_) / double(cycles_));
    for (std::size_t j = 0; j < start_.size(); ++j) io.target[j] = start_[j] + s * distance_;
  }

  std::vector<double> start_;
  double distance_;
  std::int64_t cycles_;
  std::int64_t enabled_at_ = -1;
  std::vector<double> trace_;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"CANopen master ramp for the vcan tests"};
  std::string bus_spec = "socketcan:vcan0", machine_file, trace_file;
  std::int64_t cycles = 2000, ramp_cycles = 1000;
  double ramp = 10.0;
  app.add_option("--bus", bus_spec, "socketcan:IFACE or loopback");
  app.add_option("--machine", machine_file, "machine file with [cycle], [bus], [[joints]], [[drives]]")->required();
  app.add_option("--cycles", cycles, "cycles to run");
  app.add_option("--ramp", ramp, "distance every joint moves (mm or deg)");
  app.add_option("--ramp-cycles", ramp_cycles, "cycles the ramp takes");
  app.add_option("--trace", trace_file, "CSV of every cycle's joint targets: cycle,enabled,target...");
  CLI11_PARSE(app, argc, argv);

  try {
    const auto config = read_bus_config(toml::parse_file(machine_file), machine_file);
    auto opened = open_can_bus(bus_spec);
    const auto up = bring_up_drives(*opened.bus, config);

    CanOpenMaster master(*opened.bus, up.config);
    master.seed_heartbeats(up.heartbeats);
    Ramp motion(config.joints.size(), ramp, ramp_cycles, trace_file.empty() ? 0 : std::size_t(cycles));
    master.request_enable();
    RealtimeLoop loop(master, motion, {.hz = config.cycle_hz, .fifo_priority = 80, .cycles = cycles});
    loop.start();
    loop.wait();

    const auto s = loop.stats();
    fmt::print("cycles={} enabled_at={} syncs={} overruns={} missed={}\n", s.cycles, motion.enabled_at(),
               master.sync().sent(), s.overruns, s.missed_cycles);
    fmt::print("wake_us p50={:.0f} p99={:.0f} max={:.0f} compute_us p50={:.0f} p99={:.0f} max={:.0f}\n",
               s.wake_latency.quantile_ns(0.5) / 1e3, s.wake_latency.quantile_ns(0.99) / 1e3,
               s.wake_latency.max_ns() / 1e3, s.compute.quantile_ns(0.5) / 1e3, s.compute.quantile_ns(0.99) / 1e3,
               s.compute.max_ns() / 1e3);
    for (std::size_t j = 0; j < config.joints.size(); ++j)
      fmt::print("joint {} start={} actual={:.4f}\n", config.joints[j], motion.start()[j],
                 master.joints().actual[j]);
    if (!trace_file.empty()) {
      std::FILE* out = std::fopen(trace_file.c_str(), "w");
      if (!out) throw std::runtime_error(fmt::format("cannot write {}", trace_file));
      motion.write_trace(out);
      std::fclose(out);
    }
    if (master.has_fault()) {
      fmt::print("fault: {}\n", describe(master.fault()));
      return 1;
    }
    if (motion.enabled_at() < 0) {
      fmt::print("fault: drives never reached Operation enabled\n");
      return 1;
    }
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
