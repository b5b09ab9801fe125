// nurbsctl: commands one nurbsd over DDS and shows its status.
// Exit status: 0 accepted / job done, 2 command refused, 3 no daemon answered, 4 job aborted,
// 5 job ended in fault, 1 anything else (bad usage, DDS failure).
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <vector>
#include <optional>
#include <string>
#include <thread>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "hal/dds/DdsDomain.hpp"
#include "hal/dds/DdsMachineClient.hpp"
#include "hal/dds/DdsSecurity.hpp"
#include "hal/dds/DdsStatusReader.hpp"
#include "tools/nurbsctl/JobWatch.hpp"
#include "tools/nurbsctl/StatusView.hpp"

namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
using nurbsd::hal::DdsMachineClient;
using nurbsd::hal::StatusSample;

enum Exit : int { ok = 0, failed = 1, refused = 2, no_daemon = 3, job_aborted = 4, job_fault = 5 };

std::atomic<bool> interrupted{false};
extern "C" void on_interrupt(int) { interrupted.store(true); }

std::string client_name() {
  char host[256] = {};
  ::gethostname(host, sizeof host - 1);
  return fmt::format("nurbsctl@{}:{}", host, ::getpid());
}

// Every machine this identity may see, with its newest status, heard within `timeout` (after the
// first one, the others get a moment to show up too).
std::map<std::string, nurbsd::hal::ReceivedStatus> discover_machines(const nurbsd::hal::DdsDomain& dds,
                                                                     std::chrono::milliseconds timeout,
                                                                     std::chrono::milliseconds settle) {
  nurbsd::hal::DdsStatusReader reader(dds, dds.security().machines());
  std::map<std::string, nurbsd::hal::ReceivedStatus> seen;
  auto deadline = Clock::now() + timeout;
  bool settling = false;
  while (Clock::now() < deadline) {
    for (auto& received : reader.take(deadline - Clock::now())) seen[received.status.machine] = std::move(received);
    if (!seen.empty() && !settling) {
      settling = true;
      deadline = std::min(deadline, Clock::now() + settle);
    }
  }
  return seen;
}

// The one machine on the domain, when --machine was not given.
std::optional<std::string> discover_machine(const nurbsd::hal::DdsDomain& dds, std::chrono::milliseconds timeout) {
  const auto seen = discover_machines(dds, timeout, 300ms);
  if (seen.size() == 1) return seen.begin()->first;
  if (seen.empty()) {
    fmt::print(stderr, "nurbsctl: no nurbsd answering on this DDS domain within {} ms\n", timeout.count());
  } else {
    std::string names;
    for (const auto& [name, _] : seen) names += (names.empty() ? "" : ", ") + name;
    fmt::print(stderr, "nurbsctl: several machines on this DDS domain ({}): choose one with --machine\n", names);
  }
  return std::nullopt;
}

// Sends one command; prints the daemon's answer. Returns ok, refused or no_daemon.
Exit command(DdsMachineClient& client, const std::string& verb, const std::string& argument,
             std::chrono::milliseconds timeout, bool quiet = false) {
  const auto reply = client.request(verb, argument, timeout);
  if (!reply) {
    fmt::print(stderr, "nurbsctl: {}: no reply from nurbsd within {} ms\n", verb, timeout.count());
    return no_daemon;
  }
  if (!reply->accepted) {
    fmt::print(stderr, "nurbsctl: refused: {}\n", reply->message);
    return refused;
  }
  if (!quiet) fmt::print("{}: {}\n", verb, reply->message);
  return ok;
}

// `nurbsctl fleet`: one line per machine this identity may see.
Exit fleet(const nurbsd::hal::DdsDomain& dds, std::chrono::milliseconds timeout) {
  const auto seen = discover_machines(dds, timeout, 1000ms);
  if (seen.empty()) {
    fmt::print(stderr, "nurbsctl: no machine visible to this identity within {} ms\n", timeout.count());
    return no_daemon;
  }
  fmt::print("{:<20} {:<8} {:>6} {:>7}  {:<24} {}\n", "MACHINE", "STATE", "LINE", "PATH", "PROGRAM", "DAEMON");
  for (const auto& [name, received] : seen) {
    const StatusSample& s = received.status;
    fmt::print("{:<20} {:<8} {:>6} {:>6.1f}%  {:<24} {}{}\n", name, s.state, s.line, 100.0 * s.progress,
               s.program.empty() ? "-" : s.program, received.daemon, s.error.empty() ? "" : "  error: " + s.error);
  }
  return ok;
}

Exit watch(DdsMachineClient& client) {
  const bool tty = ::isatty(STDOUT_FILENO) != 0;
  auto last_print = Clock::time_point{};
  std::string last_state;
  while (!interrupted.load()) {
    const auto status = client.next_status(200ms);
    if (!status) continue;
    const auto now = Clock::now();
    if (status->state == last_state && now - last_print < 500ms) continue;  // a readable pace
    last_state = status->state;
    last_print = now;
    fmt::print("{}{}{}", tty ? "\r" : "", nurbsd::ctl::progress_line(*status), tty ? "\033[K" : "\n");
    std::fflush(stdout);
  }
  if (tty) fmt::print("\n");
  return ok;
}

void print_summary(const StatusSample& end, const std::string& file, Clock::duration took) {
  fmt::print("{} {}: {} after {:.2f} s, {:.1f} % of the path, last line {}{}\n", end.machine, file, end.state,
             std::chrono::duration<double>(took).count(), 100.0 * end.progress, end.line,
             end.error.empty() ? "" : ", error: " + end.error);
}

// resume_stops: answer every program stop (M0, M1, M60, M6) with resume, saying so (an unattended
// run on simulated drives: nobody stands at the machine to change a tool).
Exit run(DdsMachineClient& client, const std::string& file, const std::string& start_argument,
         std::chrono::milliseconds timeout, bool resume_stops) {
  if (const Exit e = command(client, "load", file, timeout, true); e != ok) return e;
  if (const Exit e = command(client, "start", start_argument, timeout, start_argument.empty()); e != ok) return e;
  const bool tty = ::isatty(STDOUT_FILENO) != 0;
  const auto started = Clock::now();
  nurbsd::ctl::JobWatch job;
  int printed_tenth = -1;
  bool abort_sent = false;
  bool resume_sent = false;  // for the stop the job stands at; again once the job has moved on
  auto last_heard = Clock::now();
  for (;;) {
    if (interrupted.load() && !abort_sent) {
      fmt::print(stderr, "\nnurbsctl: interrupted: aborting the job\n");
      abort_sent = true;
      command(client, "abort", "", timeout, true);
    }
    const std::vector<StatusSample> taken = client.take_status(100ms);
    if (taken.empty()) {
      if (Clock::now() - last_heard > timeout) {
        fmt::print(stderr, "\nnurbsctl: nurbsd went silent for {} ms\n", timeout.count());
        return no_daemon;
      }
      continue;
    }
    last_heard = Clock::now();
    const std::optional<StatusSample> ended = job.feed(taken);
    if (!job.started()) continue;
    const StatusSample* status = ended ? &*ended : &taken.back();
    if (status->state != "paused") resume_sent = false;
    if (resume_stops && !ended && !resume_sent && status->state == "paused" && !status->stop.empty()) {
      fmt::print("{}nurbsctl: program stop: {}: resume (--resume-stops)\n", tty ? "\n" : "", status->stop);
      resume_sent = true;
      if (const Exit e = command(client, "resume", "", timeout, true); e != ok) return e;
    }
    const int tenth = static_cast<int>(status->progress * 10.0);
    if (tty) {
      fmt::print("\r{}\033[K", nurbsd::ctl::progress_line(*status));
    } else if (tenth != printed_tenth || ended) {
      fmt::print("{}\n", nurbsd::ctl::progress_line(*status));
      printed_tenth = tenth;
    }
    std::fflush(stdout);
    if (!ended) continue;
    if (tty) fmt::print("\n");
    print_summary(*status, file, Clock::now() - started);
    if (status->state == "done") return ok;
    return status->state == "aborted" ? job_aborted : job_fault;
  }
}


// Waits until the machine leaves `state` (a jog or an MDI ends); prints where it stands.
Exit follow_until_not(DdsMachineClient& client, const std::string& state, std::chrono::milliseconds timeout) {
  const auto began = Clock::now();
  auto last_heard = began;
  bool seen = false;
  for (;;) {
    if (interrupted.exchange(false)) command(client, "abort", "", timeout, true);
    const auto status = client.next_status(100ms);
    if (!status) {
      if (Clock::now() - last_heard > timeout) {
        fmt::print(stderr, "nurbsctl: nurbsd went silent for {} ms\n", timeout.count());
        return no_daemon;
      }
      continue;
    }
    last_heard = Clock::now();
    if (status->state == state) {
      seen = true;
      continue;
    }
    // The reply comes before the status that shows the new state: give that a moment.
    if (!seen && status->state != "fault" && Clock::now() - began < 500ms) continue;
    fmt::print("{}", nurbsd::ctl::status_report(*status));
    return status->state == "fault" ? job_fault : ok;
  }
}

// A continuous jog: the command repeated as its dead-man keep-alive until `hold_s` passed or Ctrl-C;
// then the daemon stops it on its ramp by itself.
Exit jog(DdsMachineClient& client, const std::string& argument, double hold_s, bool incremental,
         std::chrono::milliseconds timeout) {
  if (const Exit e = command(client, "jog", argument, timeout); e != ok) return e;
  if (!incremental) {
    const auto until = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(hold_s));
    while (!interrupted.load() && Clock::now() < until) {
      std::this_thread::sleep_for(40ms);  // well inside the daemon's 120 ms keep-alive
      const auto reply = client.request("jog", argument, timeout);
      if (!reply) return no_daemon;
      if (!reply->accepted) break;  // at the soft limit, or stopped: the daemon said why in its status
    }
    interrupted.store(false);
  }
  return follow_until_not(client, "jogging", timeout);
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"nurbsctl: command a nurbsd over DDS"};
  app.require_subcommand(1);
  std::string machine;
  int domain = -1;
  double timeout_s = 5.0;
  std::string file;
  std::string factor;
  bool watch_flag = false;
  std::string identity;
  std::string daemon_identity;
  bool insecure = false;
  app.add_option("--identity", identity, "DDS Security identity folder (tools/nurbsd-cell)")->envname("NURBSD_IDENTITY");
  app.add_flag("--insecure", insecure, "no DDS Security (only a daemon run --insecure answers)")
      ->envname("NURBSD_INSECURE");
  app.add_option("--daemon-identity", daemon_identity,
                 "follow only the daemon with this certificate subject (default: the first one heard)");
  app.add_option("--machine", machine, "machine name (default: $NURBSD_MACHINE, else the only one on the domain)");
  app.add_option("--domain", domain, "DDS domain id (default: from CYCLONEDDS_URI, else 0)")->check(CLI::Range(0, 232));
  app.add_option("--timeout", timeout_s, "seconds to wait for the daemon and for each reply")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_subcommand("load", "validate and load a program (path relative to the daemon's program directory)")
      ->add_option("FILE", file)
      ->required();
  int start_line = 0;
  bool start_check = false;
  auto* start_cmd = app.add_subcommand("start", "start the loaded program (--line N: from line N, after a safe approach)");
  start_cmd->add_option("--line", start_line, "run from this line: modal state from the lines before, then a safe "
                                              "approach (gantry: up in Z, across, down; robot: PTP; KRL: a PTP "
                                              "at 10 % joint speed to the full run's joints there)")
      ->check(CLI::PositiveNumber);
  start_cmd->add_flag("--check", start_check, "with --line: only validate and show the approach; nothing moves");
  app.add_subcommand("pause", "decelerate along the path and hold");
  app.add_subcommand("resume", "continue a paused job, or one standing at a program stop (M0, M1, M60, M6)");
  app.add_subcommand("abort", "stop the job along the path; it ends");
  app.add_subcommand("override", "feed override factor, 0 to 2")->add_option("X", factor)->required();
  app.add_subcommand("spindle-override", "spindle speed override, 50 to 120 (%)")->add_option("PERCENT", factor)->required();
  app.add_subcommand("optional-stop", "the optional-stop switch: on (M1 stops) or off")
      ->add_option("on|off", factor)
      ->required()
      ->check(CLI::IsMember({"on", "off"}));
  app.add_subcommand("reset", "leave fault (or a finished job) for idle; the drives stay disabled");
  app.add_subcommand("enable", "bring the drives to Operation enabled where they stand (start does it too)");
  app.add_subcommand("disable", "disable the drives (no job may be moving)");
  app.add_subcommand("estop", "e-stop: every drive to quick stop at once, no planning; fault until reset");
  std::string jog_axis;
  double jog_speed = 0.0, jog_for_s = 1e9;
  std::optional<double> jog_distance;
  std::string jog_frame;
  auto* jog_cmd = app.add_subcommand("jog", "move one axis or joint by hand: continuous while nurbsctl runs "
                                             "(its keep-alive; Ctrl-C or --for ends it), or by --distance");
  jog_cmd->add_option("AXIS", jog_axis, "X, Y, Z; on a robot also A, B, C (the tool turned about Z, Y, X through the tool point) and A1..A6 (joints)")->required();
  jog_cmd->add_option("SPEED", jog_speed, "mm/s or deg/s; its sign is the direction of a continuous jog")->required();
  jog_cmd->add_option("--distance", jog_distance, "incremental jog by this much (mm or deg, signed)");
  jog_cmd->add_option("--frame", jog_frame, "robot X/Y/Z/A/B/C: base (default) or tool")->check(CLI::IsMember({"base", "tool"}));
  jog_cmd->add_option("--for", jog_for_s, "continuous jog: stop sending the keep-alive after this many seconds")
      ->check(CLI::PositiveNumber);
  std::vector<std::string> mdi_lines;
  app.add_subcommand("mdi", "run program lines (G-code, or KRL on a robot) from where the machine stands; "
                            "modal state carries over")
      ->add_option("LINE", mdi_lines, "one or more lines; each argument is a line")
      ->required();
  std::string home_axis;
  app.add_subcommand("home", "find home as the machine file's [homing] says (every axis, in its order), and "
                             "follow it until it ends; a machine that requires it refuses start and MDI before")
      ->add_option("AXIS", home_axis, "only this axis or joint (a gantry's Y: both motors)");
  app.add_subcommand("status", "show the machine's status")->add_flag("--watch", watch_flag, "follow it until Ctrl-C");
  auto* run_cmd = app.add_subcommand("run", "load, start and follow a program until it ends");
  run_cmd->add_option("FILE", file)->required();
  run_cmd->add_option("--line", start_line, "start at this line (as start --line)")->check(CLI::PositiveNumber);
  bool resume_stops = false;
  run_cmd->add_flag("--resume-stops", resume_stops,
                    "resume at every program stop (M0, M1, M60, M6) at once, saying so: for unattended runs on "
                    "simulated drives");
  app.add_subcommand("fleet", "list every machine this identity may see, with its state");
  CLI11_PARSE(app, argc, argv);

  spdlog::set_pattern("nurbsctl: %l: %v");
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  const auto timeout = std::chrono::milliseconds(static_cast<long>(timeout_s * 1000.0));
  try {
    const auto security = nurbsd::hal::DdsSecurity::from_command_line("nurbsctl", identity, insecure);
    if (!security.secure()) fmt::print(stderr, "nurbsctl: DDS Security OFF (--insecure)\n");
    nurbsd::hal::DdsDomain dds(domain < 0 ? DDS_DOMAIN_DEFAULT : static_cast<dds_domainid_t>(domain), security);
    const std::string verb = app.get_subcommands().front()->get_name();
    if (verb == "fleet") return fleet(dds, timeout);
    if (machine.empty()) {
      if (const char* env = std::getenv("NURBSD_MACHINE")) machine = env;
    }
    if (machine.empty()) {
      const auto found = discover_machine(dds, timeout);
      if (!found) return no_daemon;
      machine = *found;
    }
    DdsMachineClient client(dds, machine, client_name(), daemon_identity);
    if (!client.wait_for_daemon(timeout)) {
      fmt::print(stderr, "nurbsctl: no nurbsd for machine '{}' answering within {} ms\n", machine, timeout.count());
      return no_daemon;
    }
    if (verb == "status") {
      if (watch_flag) return watch(client);
      fmt::print("{}", nurbsd::ctl::status_report(*client.last_status()));
      return ok;
    }
    const std::string start_argument =
        start_line > 0 ? std::to_string(start_line) + (start_check ? " check" : "") : std::string{};
    if (verb == "run") return run(client, file, start_argument, timeout, resume_stops);
    if (verb == "start") return command(client, verb, start_argument, timeout);
    if (verb == "jog") {
      std::string argument = (jog_frame.empty() ? "" : jog_frame + " ") + jog_axis + " " + fmt::format("{}", jog_speed);
      if (jog_distance) argument += fmt::format(" {}", *jog_distance);
      return jog(client, argument, jog_for_s, jog_distance.has_value(), timeout);
    }
    if (verb == "home") {
      if (const Exit e = command(client, "home", home_axis, timeout); e != ok) return e;
      return follow_until_not(client, "homing", timeout);
    }
    if (verb == "mdi") {
      std::string lines;
      for (const auto& l : mdi_lines) lines += (lines.empty() ? "" : " | ") + l;
      if (const Exit e = command(client, "mdi", lines, timeout); e != ok) return e;
      return follow_until_not(client, "mdi", timeout);
    }
    return command(client, verb, verb == "load" ? file : factor, timeout);
  } catch (const std::exception& e) {
    fmt::print(stderr, "nurbsctl: {}\n", e.what());
    return failed;
  }
}
