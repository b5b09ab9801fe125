#include "tools/nurbsd/DaemonMain.hpp"

#include <atomic>
#include <chrono>
#include <csignal>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "hal/dds/DdsCommandChannel.hpp"
#include "hal/dds/DdsDomain.hpp"
#include "hal/dds/DdsEmergencyStopListener.hpp"
#include "hal/dds/DdsSecurity.hpp"
#include "hal/dds/DdsStatusPublisher.hpp"
#include "tools/nurbsd/JobDaemon.hpp"
#include "tools/nurbsd/JournalLog.hpp"
#include "tools/nurbsd/MachineName.hpp"
#include "tools/nurbsd/RunMarker.hpp"

namespace nurbsd::daemon {

namespace {

using Clock = std::chrono::steady_clock;
constexpr auto status_period = std::chrono::milliseconds(40);  // 25 Hz: above the 20 Hz promised

std::atomic<bool> stop_requested{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void request_stop(int) { stop_requested.store(true); }

void serve_until_stopped(JobDaemon& daemon, hal::DdsCommandChannel& commands, hal::DdsStatusPublisher& status) {
  auto next_status = Clock::now();
  while (!stop_requested.load()) {
    commands.wait(std::max(next_status - Clock::now(), Clock::duration::zero()));
    const JobState before = daemon.state();
    const bool answered = commands.serve([&](const hal::CommandSample& c) { return daemon.handle(c); }) > 0;
    const bool moved = daemon.poll();
    const auto now = Clock::now();
    if (answered || moved || daemon.state() != before || now >= next_status) {
      status.publish(daemon.status());
      // Keeps the 25 Hz schedule through small delays; after a long stall it starts afresh.
      if (now >= next_status) next_status = std::max(next_status + status_period, now - status_period);
    }
  }
}

}  // namespace

int run_daemon(int argc, char** argv, const ExecutorFactory& make_executor) {
  CLI::App app{"nurbsd: motion-control daemon for one machine, commanded over DDS"};
  DaemonOptions options;
  std::string bus = "sim";
  std::string programs = "/var/lib/nurbsd/programs";
  int domain = -1;
  std::string identity;
  bool insecure = false;
  app.add_option("--identity", identity, "DDS Security identity folder (tools/nurbsd-cell)")->envname("NURBSD_IDENTITY");
  app.add_flag("--insecure", insecure, "no DDS Security: anyone on the domain may command this machine (tests only)")
      ->envname("NURBSD_INSECURE");
  app.add_option("--machine", options.machine_file, "machine file (machines/NAME.toml)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--bus", bus, "socketcan:IFACE, or sim for simulated drives on the in-process bus")
      ->capture_default_str();
  app.add_option("--programs", programs, "program directory: LOAD paths are relative to it")
      ->capture_default_str()
      ->check(CLI::ExistingDirectory);
  app.add_option("--domain", domain, "DDS domain id (default: from CYCLONEDDS_URI, else 0)")->check(CLI::Range(0, 232));
  CLI11_PARSE(app, argc, argv);

  log_to_stdout_for_journald();
  // From here on a stop request is honoured in order, even one that comes during start-up.
  std::signal(SIGTERM, request_stop);
  std::signal(SIGINT, request_stop);
  try {
    options.bus = BusSpec::parse(bus);
    options.machine = std::make_shared<const machine::MachineFile>(machine::load_machine_file(options.machine_file));
    const std::string& name = options.machine->name;
    if (const std::string problem = machine_name_problem(name); !problem.empty())
      throw std::runtime_error(fmt::format("{}: key 'name': '{}' is not a machine name: expected {}",
                                           options.machine_file.string(), name, problem));
    options.programs = programs;
    ProgramPath program_path(options.programs);
    const std::string program_directory = program_path.directory().string();
    const hal::DdsSecurity security = hal::DdsSecurity::from_command_line("nurbsd", identity, insecure);
    if (security.secure()) {
      spdlog::info("DDS Security: {}", security.describe());
    } else {
      spdlog::warn("DDS Security OFF (--insecure): any process on the domain may command machine '{}'",
                   name);
    }
    hal::DdsDomain dds(domain < 0 ? DDS_DOMAIN_DEFAULT : static_cast<dds_domainid_t>(domain), security);
    hal::DdsCommandChannel commands(dds, name);
    hal::DdsStatusPublisher status(dds, name);

    const RunMarker marker(RunMarker::default_directory(), name);
    std::string restarted;
    if (!marker.crashed_run().empty()) {
      restarted = fmt::format("restarted after nurbsd died ({}): the drives stay disabled until `enable` or `start`",
                              marker.crashed_run());
      spdlog::warn("machine '{}': {}", name, restarted);
    }
    std::string why;
    std::unique_ptr<JobExecutor> executor = make_executor(options, why);
    if (!executor) {
      spdlog::critical("machine '{}': no job executor: {}", name, why);
      return 1;
    }
    // An e-stop reaches the drives from its own thread, whatever the command thread is doing.
    JobExecutor* stoppable = executor.get();
    hal::DdsEmergencyStopListener estop(dds, name, [stoppable] { stoppable->trip_emergency_stop(); });
    JobDaemon daemon(name, std::move(program_path), *executor);
    daemon.set_notice(restarted);
    spdlog::info("machine '{}' ({}) on bus {}, programs in {}: ready", name,
                 options.machine_file.string(), options.bus.to_string(), program_directory);
    int exit_status = 0;
    try {
      serve_until_stopped(daemon, commands, status);
      spdlog::info("stop requested");
    } catch (const std::exception& e) {
      // Whatever broke, the machine is brought to a stop before the process goes.
      spdlog::critical("daemon loop: {}", e.what());
      exit_status = 1;
    }
    daemon.shutdown();
    status.publish(daemon.status());
    return exit_status;
  } catch (const std::exception& e) {
    spdlog::critical("{}", e.what());
    return 1;
  }
}

}  // namespace nurbsd::daemon
