#pragma once
// What nurbsd-web answers, apart from the socket: the page and its assets, the program
// directory (list, text, planned toolpath) and the command relay. Every request is checked
// here: the Host (no DNS rebinding onto a loopback pendant), the login token when one is set,
// the Origin of anything that changes state, the size and shape of every body. A refusal
// always says why, as JSON {"error": ...}.
#include <chrono>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "tools/machine-file/MachineFile.hpp"
#include "tools/nurbsd-web/DdsBridge.hpp"
#include "tools/nurbsd-web/JogHold.hpp"
#include "tools/nurbsd/ProgramPath.hpp"

namespace nurbsd::web {

struct HttpRequest {
  std::string method;
  std::string target;  // path and query, as sent
  std::map<std::string, std::string> headers;  // names lower case
  std::string body;
};

struct HttpResponse {
  int status = 200;
  std::string content_type = "application/json";
  std::string body;
  std::vector<std::pair<std::string, std::string>> headers;
};

struct PendantOptions {
  std::filesystem::path assets;        // the page: index.html and its modules
  std::filesystem::path programs;      // program directory (the daemon's)
  std::filesystem::path machine_file;  // for the toolpath preview
  std::string token;                   // empty: no login (loopback only)
  std::vector<std::string> hosts;      // Host headers accepted, e.g. "127.0.0.1:8080"
  std::chrono::milliseconds command_timeout{3000};
};

class PendantApi {
 public:
  static constexpr std::size_t max_body_bytes = 4096;

  // Throws when the assets, program directory or machine file cannot be read.
  PendantApi(PendantOptions options, DdsBridge& bridge);

  // The Host headers this pendant answers to, known once the server has bound its port.
  void set_hosts(std::vector<std::string> hosts) { options_.hosts = std::move(hosts); }
  HttpResponse handle(const HttpRequest& request);
  // nullopt when `request` may open the status stream, else the refusal.
  std::optional<HttpResponse> refuse_stream(const HttpRequest& request) const;

  static HttpResponse error(int status, const std::string& reason);

 private:
  std::optional<HttpResponse> refuse(const HttpRequest& request, bool changes_state) const;
  HttpResponse login(const HttpRequest& request) const;
  HttpResponse programs() const;
  HttpResponse program(const std::map<std::string, std::string>& query) const;
  HttpResponse preview(const std::map<std::string, std::string>& query);
  HttpResponse command(const HttpRequest& request);
  HttpResponse jog(const HttpRequest& request);
  HttpResponse machine() const;

  PendantOptions options_;
  DdsBridge& bridge_;
  daemon::ProgramPath program_path_;
  machine::MachineFile machine_;
  JogHold jog_hold_;
  std::map<std::string, std::pair<std::string, std::string>> assets_;  // path -> (type, content)
};

// "a=1&b=x%20y" -> {a: 1, b: "x y"}; nullopt on a bad escape.
std::optional<std::map<std::string, std::string>> parse_query(const std::string& query);

}  // namespace nurbsd::web
