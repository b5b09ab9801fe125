// How long a command takes from a client to the daemon side and its reply back, through the
// DDS wrapper: two participants in one process, which Cyclone connects without the network, so
// this is the cost of the wrapper and the middleware; between processes add the loopback hops.
#include <benchmark/benchmark.h>

#include "hal/dds/DdsMachineClient.hpp"
#include "tests/hal/dds/DdsTestDaemon.hpp"

namespace nurbsd::hal {
namespace {

void bench_dds_command_round_trip(benchmark::State& state) {
  constexpr dds_domainid_t domain = 99;
  DdsTestDaemon daemon(domain, "bench", [](const CommandSample&) { return Verdict{true, "ok"}; });
  DdsDomain dds(domain);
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
}
BENCHMARK(bench_dds_command_round_trip)->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace
}  // namespace nurbsd::hal

BENCHMARK_MAIN();
