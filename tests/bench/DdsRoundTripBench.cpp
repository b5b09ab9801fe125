// How long a command takes from a client to the daemon side and its reply back, and a status from
// the daemon side to a client, through the DDS wrapper on loopback, each insecure and with DDS
// Security (a cell made by tools/nurbsd-cell: authentication, access control, everything ENCRYPTed),
// so the difference is the cost of security. The daemon side runs in a process of its own (this
// program again, --daemon-side), as in use: with Cyclone 0.10.2 a secured client participant next
// to a secured daemon participant in one process has its reader refused ("Not Allowed By Security").
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <thread>

#include <benchmark/benchmark.h>

#include "hal/dds/DdsMachineClient.hpp"
#include "hal/dds/DdsSecurity.hpp"
#include "hal/dds/DdsStatusPublisher.hpp"
#include "hal/dds/DdsStatusReader.hpp"
#include "tests/hal/dds/DdsTestDaemon.hpp"

#ifndef NURBSD_SOURCE_DIR
#error "NURBSD_SOURCE_DIR: the source tree (for tools/nurbsd-cell)"
#endif

extern char** environ;

namespace nurbsd::hal {
namespace {

using Clock = std::chrono::steady_clock;

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch()).count();
}

// One cell for the whole run, every domain of it; empty path when it could not be made.
const std::filesystem::path& bench_cell() {
  static const std::filesystem::path cell = [] {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("nurbsd-bench-cell-" + std::to_string(::getpid()));
    bool made = true;
    for (const int domain : {96, 98}) {
      const std::string command = std::string(NURBSD_SOURCE_DIR) + "/tools/nurbsd-cell " + (dir / std::to_string(domain)).string() +
                                  " --domain " + std::to_string(domain) + " daemon:bench operator:bench-client=bench > /dev/null";
      made = made && std::system(command.c_str()) == 0;
    }
    return made ? dir : std::filesystem::path{};
  }();
  return cell;
}

DdsSecurity security_of(const std::string& identity) {
  return identity.empty() ? DdsSecurity::insecure() : DdsSecurity::from_identity(identity);
}

// The daemon side, in this process (--daemon-side KIND DOMAIN [IDENTITY]) until its stdin closes.
// commands: answers every command at once. status: publishes a status every 5 ms stamped with its
// publish time (CLOCK_MONOTONIC, ns) in `cycles`, which the client's process reads as well.
int daemon_side(const std::string& kind, dds_domainid_t domain, const std::string& identity) {
  const DdsSecurity security = security_of(identity);
  std::atomic<bool> open{true};
  std::thread watch([&open] {
    char c;
    while (::read(0, &c, 1) > 0) {
    }
    open.store(false);
  });
  if (kind == "commands") {
    AdmissionLimits unlimited;
    unlimited.commands_per_second = 1e9;
    unlimited.burst = 1e9;
    DdsTestDaemon daemon(domain, "bench", [](const CommandSample&) { return Verdict{true, "ok"}; }, security, unlimited);
    while (open.load()) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  } else {
    DdsDomain dds(domain, security);
    DdsStatusPublisher publisher(dds, "bench");
    StatusSample status;
    status.state = "running";
    while (open.load()) {
      status.cycles = static_cast<std::uint64_t>(now_ns());
      publisher.publish(status);
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
  watch.join();
  return 0;
}

// This program again as the daemon side; closing its stdin ends it.
class DaemonSide {
 public:
  DaemonSide(const char* kind, dds_domainid_t domain, const std::string& identity) {
    int fds[2];
    if (::pipe(fds) != 0) return;
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[0], 0);
    posix_spawn_file_actions_addclose(&actions, fds[1]);
    const std::string d = std::to_string(domain);
    std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
    std::vector<char*> argv{self.data(), const_cast<char*>("--daemon-side"), const_cast<char*>(kind), const_cast<char*>(d.c_str())};
    std::string id = identity;
    if (!id.empty()) argv.push_back(id.data());
    argv.push_back(nullptr);
    if (posix_spawn(&pid_, self.c_str(), &actions, nullptr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
    ::close(fds[0]);
    stdin_ = fds[1];
  }
  ~DaemonSide() {
    if (stdin_ >= 0) ::close(stdin_);
    if (pid_ > 0) ::waitpid(pid_, nullptr, 0);
  }
  bool running() const { return pid_ > 0; }

 private:
  pid_t pid_ = -1;
  int stdin_ = -1;
};

// The client's identity and the daemon side's, empty when insecure; false (and the benchmark
// skipped) when the cell could not be made.
bool identities(bool secured, dds_domainid_t domain, std::string& daemon, std::string& client, benchmark::State& state) {
  if (!secured) return true;
  if (bench_cell().empty()) {
    state.SkipWithError("tools/nurbsd-cell failed");
    return false;
  }
  daemon = (bench_cell() / std::to_string(domain) / "nurbsd-bench").string();
  client = (bench_cell() / std::to_string(domain) / "bench-client").string();
  return true;
}

void bench_dds_command_round_trip(benchmark::State& state) {
  const bool secured = state.range(0) != 0;
  const dds_domainid_t domain = secured ? 98 : 99;
  std::string daemon_identity, client_identity;
  if (!identities(secured, domain, daemon_identity, client_identity, state)) return;
  DaemonSide daemon("commands", domain, daemon_identity);
  DdsDomain dds(domain, security_of(client_identity));
  DdsMachineClient client(dds, "bench", "bench-client");
  if (!daemon.running() || !client.wait_for_daemon(std::chrono::seconds(30))) {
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

// From publish() on the daemon side until the client's reader has the sample (manual time: the
// sample's own stamp to its arrival, both on CLOCK_MONOTONIC of this host).
void bench_dds_status_latency(benchmark::State& state) {
  const bool secured = state.range(0) != 0;
  const dds_domainid_t domain = secured ? 96 : 97;
  std::string daemon_identity, client_identity;
  if (!identities(secured, domain, daemon_identity, client_identity, state)) return;
  DaemonSide daemon("status", domain, daemon_identity);
  DdsDomain client_side(domain, security_of(client_identity));
  DdsStatusReader reader(client_side, {"bench"});
  const auto deadline = Clock::now() + std::chrono::seconds(30);
  while (daemon.running() && reader.take(std::chrono::milliseconds(100)).empty() && Clock::now() < deadline) {
  }
  if (!daemon.running() || Clock::now() >= deadline) {
    state.SkipWithError("status never arrived");
    return;
  }
  for (auto _ : state) {
    std::vector<ReceivedStatus> got;
    while (got.empty()) got = reader.take(std::chrono::seconds(1));
    const std::int64_t arrived = now_ns();
    state.SetIterationTime(static_cast<double>(arrived - static_cast<std::int64_t>(got.back().status.cycles)) * 1e-9);
  }
  state.SetLabel(secured ? "DDS Security" : "insecure");
}
BENCHMARK(bench_dds_status_latency)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond)->UseManualTime();

}  // namespace
}  // namespace nurbsd::hal

int main(int argc, char** argv) {
  if (argc >= 4 && std::strcmp(argv[1], "--daemon-side") == 0) {
    return nurbsd::hal::daemon_side(argv[2], static_cast<dds_domainid_t>(std::atoi(argv[3])), argc >= 5 ? argv[4] : "");
  }
  // Other runs on this host may use the same domains: a discovery tag of this run (inherited by the
  // daemon sides) keeps them apart.
  const char* uri = std::getenv("CYCLONEDDS_URI");
  if (!uri || !std::strstr(uri, "<Tag>")) {
    const std::string tagged = std::string(uri ? uri : "") + (uri && *uri ? "," : "") + "<Discovery><Tag>nurbsd-bench-" +
                               std::to_string(::getpid()) + "</Tag></Discovery>";
    ::setenv("CYCLONEDDS_URI", tagged.c_str(), 1);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
