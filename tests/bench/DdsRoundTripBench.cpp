// How long a command takes from a client to the daemon side and its reply back, and a status
// from the daemon side to a client, through the DDS wrapper: two participants in one process,
// which Cyclone connects without the network, so this is the cost of the wrapper and the
// middleware; between processes add the loopback hops. Each runs insecure and with DDS Security
// (a cell made by tools/nurbsd-cell: authentication, access control, everything ENCRYPTed), so
// the difference is the cost of security.
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <benchmark/benchmark.h>

#include "hal/dds/DdsMachineClient.hpp"
#include "hal/dds/DdsSecurity.hpp"
#include "hal/dds/DdsStatusPublisher.hpp"
#include "hal/dds/DdsStatusReader.hpp"
#include "tests/hal/dds/DdsTestDaemon.hpp"

#ifndef NURBSD_SOURCE_DIR
#error "NURBSD_SOURCE_DIR: the source tree (for tools/nurbsd-cell)"
#endif

namespace nurbsd::hal {
namespace {

using Clock = std::chrono::steady_clock;

// One cell for the whole run; empty path when it could not be made.
const std::filesystem::path& bench_cell(dds_domainid_t domain) {
  static const std::filesystem::path cell = [domain] {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("nurbsd-bench-cell-" + std::to_string(::getpid()));
    const std::string command = std::string(NURBSD_SOURCE_DIR) + "/tools/nurbsd-cell " + dir.string() + " --domain " +
                                std::to_string(domain) + " daemon:bench operator:bench-client=bench > /dev/null";
    return std::system(command.c_str()) == 0 ? dir : std::filesystem::path{};
  }();
  return cell;
}

struct Sides {
  DdsSecurity daemon = DdsSecurity::insecure();
  DdsSecurity client = DdsSecurity::insecure();
};

bool sides(bool secured, dds_domainid_t domain, Sides& out, benchmark::State& state) {
  if (!secured) return true;
  const auto& cell = bench_cell(domain);
  if (cell.empty()) {
    state.SkipWithError("tools/nurbsd-cell failed");
    return false;
  }
  out.daemon = DdsSecurity::from_identity(cell / "nurbsd-bench");
  out.client = DdsSecurity::from_identity(cell / "bench-client");
  return true;
}

void bench_dds_command_round_trip(benchmark::State& state) {
  const bool secured = state.range(0) != 0;
  const dds_domainid_t domain = secured ? 98 : 99;
  Sides s;
  if (!sides(secured, domain, s, state)) return;
  AdmissionLimits unlimited;
  unlimited.commands_per_second = 1e9;
  unlimited.burst = 1e9;
  DdsTestDaemon daemon(domain, "bench", [](const CommandSample&) { return Verdict{true, "ok"}; }, s.daemon, unlimited);
  DdsDomain dds(domain, s.client);
  DdsMachineClient client(dds, "bench", "bench-client");
  if (!client.wait_for_daemon(std::chrono::seconds(20))) {
    state.SkipWithError("no daemon side matched");
    return;
  }
  for (auto _ : state) {
    const auto reply = client.request("start", "", std::chrono::seconds(5));
    if (!reply) {
      state.SkipWithError("no reply");
      return;
    }
    benchmark::DoNotOptimize(reply->accepted);
  }
  state.SetLabel(secured ? "DDS Security" : "insecure");
}
BENCHMARK(bench_dds_command_round_trip)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond)->UseRealTime();

// From publish() on the daemon side until the client's reader has the sample.
void bench_dds_status_latency(benchmark::State& state) {
  const bool secured = state.range(0) != 0;
  const dds_domainid_t domain = secured ? 96 : 97;
  Sides s;
  if (!sides(secured, domain, s, state)) return;
  DdsDomain daemon_side(domain, s.daemon);
  DdsStatusPublisher publisher(daemon_side, "bench");
  DdsDomain client_side(domain, s.client);
  DdsStatusReader reader(client_side, {"bench"});
  StatusSample status;
  status.state = "running";
  const auto deadline = Clock::now() + std::chrono::seconds(20);
  bool heard = false;
  while (!heard && Clock::now() < deadline) {
    publisher.publish(status);
    heard = !reader.take(std::chrono::milliseconds(50)).empty();
  }
  if (!heard) {
    state.SkipWithError("status never arrived");
    return;
  }
  std::uint64_t cycle = 0;
  for (auto _ : state) {
    status.cycles = ++cycle;
    publisher.publish(status);
    bool got = false;
    for (int waits = 0; !got && waits < 5; ++waits) {
      for (const auto& r : reader.take(std::chrono::seconds(1))) got = got || r.status.cycles == cycle;
    }
    if (!got) {
      state.SkipWithError("a status was lost");
      return;
    }
  }
  state.SetLabel(secured ? "DDS Security" : "insecure");
}
BENCHMARK(bench_dds_status_latency)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace
}  // namespace nurbsd::hal

BENCHMARK_MAIN();
