// nurbsd-web: a web pendant for nurbsd. A DDS client like nurbsctl that serves one page, pushes
// every machine's status to it as server-sent events and relays its commands to the daemon.
//   nurbsd-web --machine-file machines/gantry-xyz.toml --programs DIR --identity DIR [--port 8080]
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <fstream>
#include <thread>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "hal/dds/DdsDomain.hpp"
#include "hal/dds/DdsSecurity.hpp"
#include "tools/nurbsd-web/DdsBridge.hpp"
#include "tools/nurbsd-web/HttpServer.hpp"
#include "tools/nurbsd-web/PendantApi.hpp"
#include "tools/nurbsd-web/StatusHub.hpp"

namespace {

bool is_loopback(const std::string& address) {
  return address == "127.0.0.1" || address == "::1" || address.rfind("127.", 0) == 0;
}

std::string read_token(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read the token file " + file);
  std::string token;
  std::getline(in, token);
  while (!token.empty() && (token.back() == '\r' || token.back() == ' ')) token.pop_back();
  if (token.size() < 16) throw std::runtime_error("the token in " + file + " is shorter than 16 characters");
  return token;
}

std::string client_name() {
  char host[256] = {};
  ::gethostname(host, sizeof host - 1);
  return fmt::format("nurbsd-web@{}:{}", host, ::getpid());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"nurbsd-web: a web pendant for nurbsd (status, toolpath, job control in a browser)"};
  std::string bind = "127.0.0.1";
  int port = 8080;
  std::string token_file;
  std::string programs;
  std::string machine_file;
  std::string assets = NURBSD_WEB_ASSETS;
  int domain = -1;
  std::string identity;
  bool insecure = false;
  app.add_option("--bind", bind, "address to listen on; other than loopback needs --token-file")
      ->capture_default_str();
  app.add_option("--port", port, "TCP port (0: any free one, printed)")->capture_default_str()->check(CLI::Range(0, 65535));
  app.add_option("--token-file", token_file, "file whose first line is the login token (16+ characters)");
  app.add_option("--programs", programs, "the daemon's program directory (list, text and preview)")->required();
  app.add_option("--machine-file", machine_file, "machine file, for the toolpath preview")->required();
  app.add_option("--assets", assets, "folder of the page")->capture_default_str();
  app.add_option("--domain", domain, "DDS domain id (default: from CYCLONEDDS_URI, else 0)")->check(CLI::Range(0, 232));
  app.add_option("--identity", identity, "DDS Security identity folder (tools/nurbsd-cell)")->envname("NURBSD_IDENTITY");
  app.add_flag("--insecure", insecure, "no DDS Security (only a daemon run --insecure answers; tests only)")
      ->envname("NURBSD_INSECURE");
  CLI11_PARSE(app, argc, argv);
  spdlog::set_pattern("nurbsd-web: %l: %v");

  try {
    const nurbsd::hal::DdsSecurity security = nurbsd::hal::DdsSecurity::from_command_line("nurbsd-web", identity, insecure);
    std::string token;
    if (!token_file.empty()) token = read_token(token_file);
    if (!is_loopback(bind) && token.empty()) {
      fmt::print(stderr, "nurbsd-web: listening on {} (not loopback) needs a login: --token-file FILE\n", bind);
      return 1;
    }
    if (security.secure()) {
      spdlog::info("DDS Security: {}", security.describe());
    } else {
      spdlog::warn("DDS Security OFF (--insecure): any process on the domain may see and command machines");
    }

    // Every thread (DDS's too) inherits this mask, so SIGINT/SIGTERM reach only the waiter below.
    sigset_t signals;
    sigemptyset(&signals);
    sigaddset(&signals, SIGINT);
    sigaddset(&signals, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &signals, nullptr);

    nurbsd::web::StatusHub hub;
    nurbsd::hal::DdsDomain dds(domain < 0 ? DDS_DOMAIN_DEFAULT : static_cast<dds_domainid_t>(domain), security);
    nurbsd::web::DdsBridge bridge(dds, hub, client_name());
    nurbsd::web::PendantOptions options;
    options.assets = assets;
    options.programs = programs;
    options.machine_file = machine_file;
    options.token = token;
    nurbsd::web::PendantApi api(options, bridge);
    nurbsd::web::HttpServer server(bind, static_cast<std::uint16_t>(port), api, hub);
    // The Host headers it answers to: a loopback pendant must not be reachable by DNS rebinding.
    const std::string host_name = bind.find(':') != std::string::npos ? "[" + bind + "]" : bind;
    std::vector<std::string> hosts{fmt::format("{}:{}", host_name, server.port())};
    if (is_loopback(bind)) hosts.push_back(fmt::format("localhost:{}", server.port()));
    api.set_hosts(hosts);

    std::thread waiter([&] {
      int sig = 0;
      sigwait(&signals, &sig);
      spdlog::info("signal {}: stopping", sig);
      server.stop();
    });
    fmt::print("nurbsd-web: serving http://{}:{}/ (programs {}, machine file {})\n", host_name, server.port(),
               programs, machine_file);
    std::fflush(stdout);
    server.run();
    waiter.join();
    spdlog::info("stopped");
    return 0;
  } catch (const std::exception& e) {
    fmt::print(stderr, "nurbsd-web: {}\n", e.what());
    return 1;
  }
}
