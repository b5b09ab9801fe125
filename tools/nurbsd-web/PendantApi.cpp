#include "tools/nurbsd-web/PendantApi.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "tools/machine-file/ProgramTrajectory.hpp"
#include "tools/nurbsd-web/RelayedCommand.hpp"
#include "tools/nurbsd-web/ToolpathPreview.hpp"

namespace nurbsd::web {

namespace {

using nlohmann::json;

constexpr std::size_t max_listed_programs = 2000;

std::string dump(const json& j) { return j.dump(-1, ' ', false, json::error_handler_t::replace); }

HttpResponse ok(const json& j) { return {200, "application/json", dump(j), {}}; }

std::string content_type(const std::filesystem::path& file) {
  const std::string ext = file.extension().string();
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".js") return "text/javascript; charset=utf-8";
  if (ext == ".css") return "text/css; charset=utf-8";
  if (ext == ".png") return "image/png";
  if (ext == ".svg") return "image/svg+xml";
  return "application/octet-stream";
}

std::string read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Compares without leaking the position of the first difference through timing.
bool same_secret(const std::string& a, const std::string& b) {
  if (a.size() != b.size()) return false;
  unsigned char diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i) diff |= static_cast<unsigned char>(a[i] ^ b[i]);
  return diff == 0;
}

std::string cookie(const std::map<std::string, std::string>& headers, const std::string& name) {
  const auto it = headers.find("cookie");
  if (it == headers.end()) return {};
  std::istringstream list(it->second);
  std::string item;
  while (std::getline(list, item, ';')) {
    const auto start = item.find_first_not_of(' ');
    if (start == std::string::npos) continue;
    item = item.substr(start);
    if (item.rfind(name + "=", 0) == 0) return item.substr(name.size() + 1);
  }
  return {};
}

std::string header(const HttpRequest& r, const std::string& name) {
  const auto it = r.headers.find(name);
  return it == r.headers.end() ? std::string{} : it->second;
}

int hex(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::optional<std::string> url_decode(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '+') {
      out += ' ';
    } else if (s[i] == '%') {
      if (i + 2 >= s.size() || hex(s[i + 1]) < 0 || hex(s[i + 2]) < 0) return std::nullopt;
      out += static_cast<char>(hex(s[i + 1]) * 16 + hex(s[i + 2]));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

}  // namespace

std::optional<std::map<std::string, std::string>> parse_query(const std::string& query) {
  std::map<std::string, std::string> out;
  std::istringstream list(query);
  std::string item;
  while (std::getline(list, item, '&')) {
    if (item.empty()) continue;
    const auto eq = item.find('=');
    auto key = url_decode(item.substr(0, eq));
    auto value = url_decode(eq == std::string::npos ? std::string{} : item.substr(eq + 1));
    if (!key || !value) return std::nullopt;
    out[*key] = *value;
  }
  return out;
}

HttpResponse PendantApi::error(int status, const std::string& reason) {
  return {status, "application/json", dump(json{{"error", reason}}), {}};
}

PendantApi::PendantApi(PendantOptions options, DdsBridge& bridge)
    : options_(std::move(options)),
      bridge_(bridge),
      program_path_(options_.programs),
      machine_(machine::load_machine_file(options_.machine_file)),
      jog_hold_(
          [this](const std::string& machine, const std::string& argument, bool keep_alive) {
            if (!keep_alive) return bridge_.relay(machine, "jog", argument, options_.command_timeout);
            // A keep-alive answered later than the daemon's own dead-man is no use: it stopped the jog.
            return bridge_.relay(machine, "jog", argument, std::chrono::milliseconds(1000), false);
          },
          JogHold::Timing{}) {
  // The page is read once: only these files are ever served, whatever the URL says.
  for (const auto& entry : std::filesystem::recursive_directory_iterator(options_.assets)) {
    if (!entry.is_regular_file()) continue;
    std::string url(1, '/');
    url += std::filesystem::relative(entry.path(), options_.assets).generic_string();
    assets_[url] = {content_type(entry.path()), read_file(entry.path())};
  }
  if (!assets_.count("/index.html")) throw std::runtime_error("no index.html in " + options_.assets.string());
  assets_["/"] = assets_["/index.html"];
}

std::optional<HttpResponse> PendantApi::refuse(const HttpRequest& r, bool changes_state) const {
  const std::string host = header(r, "host");
  if (std::find(options_.hosts.begin(), options_.hosts.end(), host) == options_.hosts.end())
    return error(421, fmt::format("Host '{}' is not this pendant's address", host));
  if (changes_state) {
    // A page from another site cannot send JSON here without the browser sending its Origin.
    const std::string origin = header(r, "origin");
    if (!origin.empty() && origin != "http://" + host && origin != "https://" + host)
      return error(403, fmt::format("requests from origin '{}' are refused", origin));
    if (header(r, "content-type").rfind("application/json", 0) != 0)
      return error(415, "the body must be application/json");
  }
  if (!options_.token.empty() && !same_secret(cookie(r.headers, "nurbsd_web_token"), options_.token))
    return error(401, "log in first: POST /api/login {\"token\": ...}");
  return std::nullopt;
}

std::optional<HttpResponse> PendantApi::refuse_stream(const HttpRequest& r) const {
  if (r.method != "GET") return error(405, "the status stream is GET only");
  return refuse(r, false);
}

HttpResponse PendantApi::handle(const HttpRequest& r) {
  const auto q = r.target.find('?');
  const std::string path = r.target.substr(0, q);
  const auto query = parse_query(q == std::string::npos ? std::string{} : r.target.substr(q + 1));
  if (!query) return error(400, "malformed query string");
  if (r.body.size() > max_body_bytes)
    return error(413, fmt::format("body of {} bytes: at most {} are accepted", r.body.size(), max_body_bytes));

  if (path == "/api/login") {
    if (r.method != "POST") return error(405, "POST only");
    // Login needs the Host and Origin checks, not the token it is about to check.
    const std::string host = header(r, "host");
    if (std::find(options_.hosts.begin(), options_.hosts.end(), host) == options_.hosts.end())
      return error(421, fmt::format("Host '{}' is not this pendant's address", host));
    return login(r);
  }
  if (path.rfind("/api/", 0) == 0) {
    const bool post = path == "/api/command" || path == "/api/jog";
    if (post != (r.method == "POST")) return error(405, fmt::format("{} is {} only", path, post ? "POST" : "GET"));
    if (auto refused = refuse(r, post)) return *refused;
    if (path == "/api/programs") return programs();
    if (path == "/api/program") return program(*query);
    if (path == "/api/preview") return preview(*query);
    if (path == "/api/command") return command(r);
    if (path == "/api/jog") return jog(r);
    if (path == "/api/machine") return machine();
    return error(404, fmt::format("no endpoint {}", path));
  }
  if (r.method != "GET") return error(405, "GET only");
  // The page itself may load without the token: it asks for it.
  if (const std::string host = header(r, "host");
      std::find(options_.hosts.begin(), options_.hosts.end(), host) == options_.hosts.end())
    return error(421, fmt::format("Host '{}' is not this pendant's address", host));
  const auto asset = assets_.find(path);
  if (asset == assets_.end()) return error(404, fmt::format("no file {}", path));
  HttpResponse res{200, asset->second.first, asset->second.second, {}};
  res.headers.emplace_back("Cache-Control", "no-cache");
  res.headers.emplace_back("Content-Security-Policy",
                           "default-src 'self'; img-src 'self' data:; style-src 'self'; frame-ancestors 'none'");
  return res;
}

HttpResponse PendantApi::login(const HttpRequest& r) const {
  if (options_.token.empty()) return ok({{"login", "not needed"}});
  json body;
  try {
    body = json::parse(r.body);
  } catch (const json::exception& e) {
    return error(400, std::string("malformed JSON: ") + e.what());
  }
  if (!body.is_object() || !body.contains("token") || !body["token"].is_string())
    return error(400, "expected {\"token\": \"...\"}");
  if (!same_secret(body["token"].get<std::string>(), options_.token)) return error(401, "wrong token");
  HttpResponse res = ok({{"login", "ok"}});
  res.headers.emplace_back("Set-Cookie",
                           "nurbsd_web_token=" + options_.token + "; HttpOnly; SameSite=Strict; Path=/");
  return res;
}

HttpResponse PendantApi::programs() const {
  json list = json::array();
  std::error_code ec;
  const auto& dir = program_path_.directory();
  for (auto it = std::filesystem::recursive_directory_iterator(
           dir, std::filesystem::directory_options::skip_permission_denied, ec);
       !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
    if (it.depth() > 3) it.disable_recursion_pending();
    if (!it->is_regular_file(ec)) continue;
    list.push_back(std::filesystem::relative(it->path(), dir).generic_string());
    if (list.size() >= max_listed_programs) break;
  }
  std::vector<std::string> names = list.get<std::vector<std::string>>();
  std::sort(names.begin(), names.end());
  return ok({{"directory", dir.string()}, {"programs", names}});
}

HttpResponse PendantApi::program(const std::map<std::string, std::string>& query) const {
  const auto name = query.find("name");
  if (name == query.end()) return error(400, "which program? ?name=FILE");
  const daemon::ProgramRead read = program_path_.read(name->second);
  if (!read.error.empty()) return error(400, read.error);
  return ok({{"name", read.program.name}, {"text", read.program.text}});
}

HttpResponse PendantApi::preview(const std::map<std::string, std::string>& query) {
  const auto name = query.find("name");
  if (name == query.end()) return error(400, "which program? ?name=FILE");
  const daemon::ProgramRead read = program_path_.read(name->second);
  if (!read.error.empty()) return error(400, read.error);
  // From where the machine is now, as the daemon's dry run plans it; from the start position otherwise.
  Eigen::Vector3d start = machine::ProgramTrajectory::machine_start(machine_).machine;
  if (const auto m = query.find("machine"); m != query.end()) {
    if (const auto status = bridge_.status(m->second))
      start = Eigen::Vector3d(status->position[0], status->position[1], status->position[2]);
  }
  const ToolpathPreview p = plan_preview(read.program, machine_, start);
  if (!p.error.empty()) return error(422, p.error);
  json points = json::array();
  for (const PreviewPoint& pt : p.points) {
    points.push_back({pt.machine.x(), pt.machine.y(), pt.machine.z(), pt.program.x(), pt.program.y(),
                      pt.program.z(), pt.line, pt.s_mm});
  }
  return ok({{"name", read.program.name},
             {"length_mm", p.length_mm},
             {"duration_s", p.duration_s},
             {"fields", {"mx", "my", "mz", "px", "py", "pz", "line", "s_mm"}},
             {"points", points}});
}

namespace {

// The body of a command or a jog: {"machine": ..., "verb": ..., "argument": ...}, or why not.
struct CommandBody {
  std::string machine, verb, argument, hold;
  std::optional<HttpResponse> refused;
};

CommandBody parse_command_body(const std::string& text, std::initializer_list<const char*> required) {
  json body;
  try {
    body = json::parse(text);
  } catch (const json::exception& e) {
    return {{}, {}, {}, {}, PendantApi::error(400, std::string("malformed JSON: ") + e.what())};
  }
  if (!body.is_object())
    return {{}, {}, {}, {}, PendantApi::error(400, "expected a JSON object {\"machine\", \"verb\", \"argument\"}")};
  for (const char* key : required) {
    if (!body.contains(key) || !body[key].is_string())
      return {{}, {}, {}, {}, PendantApi::error(400, fmt::format("'{}' must be a string", key))};
  }
  if (body.contains("argument") && !body["argument"].is_string() && !body["argument"].is_number())
    return {{}, {}, {}, {}, PendantApi::error(400, "'argument' must be a string or a number")};
  CommandBody c;
  auto text_of = [&](const char* key) { return body.contains(key) && body[key].is_string() ? body[key].get<std::string>() : std::string(); };
  c.machine = text_of("machine");
  c.verb = text_of("verb");
  c.hold = text_of("hold");
  if (body.contains("argument"))
    c.argument = body["argument"].is_string() ? body["argument"].get<std::string>() : body["argument"].dump();
  return c;
}

HttpResponse relayed(const RelayResult& result) {
  if (!result.delivered) return PendantApi::error(503, result.message);
  return {result.accepted ? 200 : 409, "application/json",
          dump({{"accepted", result.accepted}, {"message", result.message}}), {}};
}

}  // namespace

HttpResponse PendantApi::command(const HttpRequest& r) {
  const CommandBody body = parse_command_body(r.body, {"machine", "verb"});
  if (body.refused) return *body.refused;
  const RelayedCommand c = relayed_command(body.verb, body.argument);
  if (!c.error.empty()) return error(400, c.error);
  if (c.verb == "load") {
    // Said here with the reason; the daemon checks its own directory again.
    if (const daemon::ProgramRead read = program_path_.read(c.argument); !read.error.empty())
      return error(400, read.error);
  }
  // A held jog would be kept alive through the stop: let it go first (the daemon stops it anyway).
  if (stops_jog(c.verb)) jog_hold_.release(body.machine);
  return relayed(bridge_.relay(body.machine, c.verb, c.argument, options_.command_timeout));
}

HttpResponse PendantApi::jog(const HttpRequest& r) {
  const CommandBody body = parse_command_body(r.body, {"machine", "hold"});
  if (body.refused) return *body.refused;
  if (body.hold == "release") {
    jog_hold_.release(body.machine);
    return ok({{"accepted", true}, {"message", "released: the jog stops on its ramp"}});
  }
  if (body.hold != "press" && body.hold != "renew")
    return error(400, fmt::format("'hold' must be press, renew or release, not '{}'", body.hold));
  if (std::string why = jog_refusal(body.argument, JogKind::continuous); !why.empty()) return error(400, why);
  if (body.hold == "press") return relayed(jog_hold_.press(body.machine, body.argument));
  const RelayResult renewed = jog_hold_.renew(body.machine, body.argument);
  return {renewed.accepted ? 200 : 409, "application/json",
          dump({{"accepted", renewed.accepted}, {"message", renewed.message}, {"lease_ms", jog_hold_.timing().lease.count()}}),
          {}};
}

HttpResponse PendantApi::machine() const {
  // What the page needs to offer jogs: the machine file this pendant plans with (one machine).
  json joints = json::array();
  for (const auto& j : machine_.kinematics.kinematics->joints())
    joints.push_back({{"name", j.name}, {"unit", kinematics::user_unit(j)}});
  // G54: the page's machine coordinates when no plan gives the current line's offset (a jog, MDI).
  const auto g54 = machine_.interpreter.work_offsets.find(54);
  const Eigen::Vector3d offset = g54 == machine_.interpreter.work_offsets.end() ? Eigen::Vector3d::Zero() : g54->second;
  return ok({{"name", machine_.name},
             {"kind", machine_.kind},
             {"joints", joints},
             {"g54", {offset.x(), offset.y(), offset.z()}}});
}

}  // namespace nurbsd::web
