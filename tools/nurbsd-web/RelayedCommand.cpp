#include "tools/nurbsd-web/RelayedCommand.hpp"

#include <set>

#include <fmt/format.h>

#include "hal/dds/SampleCheck.hpp"
#include "tools/nurbsd/JogCommand.hpp"
#include "tools/nurbsd/MdiSession.hpp"

namespace nurbsd::web {

namespace {

const std::set<std::string> relayed_verbs = {"load",   "start",   "pause", "resume", "abort", "reset", "override",
                                             "enable", "disable", "estop", "jog",    "mdi"};

// The daemon splits MDI lines at '|'; the page sends one line per text line.
RelayedCommand mdi(const std::string& text) {
  std::string joined;
  int line = 1;
  int column = 0;
  for (const char c : text) {
    ++column;
    if (c == '\n') {
      joined += '|';
      ++line;
      column = 0;
    } else if (c == '\r' || c == '\t') {
      joined += ' ';
    } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      return {"mdi", {}, fmt::format("mdi:{}:{}: control character 0x{:02x} in the MDI text", line, column, c)};
    } else {
      joined += c;
    }
  }
  if (daemon::mdi_lines(joined).empty()) return {"mdi", {}, "mdi: no line to run (the text is empty)"};
  if (joined.size() > hal::SampleLimits::argument_chars)
    return {"mdi", {}, fmt::format("mdi: {} characters: a command carries at most {}", joined.size(),
                                   hal::SampleLimits::argument_chars)};
  return {"mdi", joined, {}};
}

}  // namespace

std::string jog_refusal(const std::string& argument, JogKind kind) {
  if (argument.size() > hal::SampleLimits::argument_chars)
    return fmt::format("jog: argument of {} characters: at most {}", argument.size(), hal::SampleLimits::argument_chars);
  const daemon::JogParse parsed = daemon::parse_jog(argument);
  if (!parsed.command) return parsed.error;
  if (kind == JogKind::incremental && parsed.command->continuous())
    return fmt::format("jog '{}': a continuous jog needs its dead-man: POST /api/jog (or give a distance)", argument);
  if (kind == JogKind::continuous && !parsed.command->continuous())
    return fmt::format("jog '{}': a jog by a distance is a command: POST /api/command", argument);
  return {};
}

RelayedCommand relayed_command(const std::string& verb, const std::string& argument) {
  if (!relayed_verbs.count(verb))
    return {verb, {}, fmt::format("unknown verb '{}' (the pendant relays: load, start, pause, resume, abort, reset, "
                                  "override, enable, disable, estop, jog, mdi)", verb)};
  if (verb == "mdi") return mdi(argument);
  if (verb == "jog") {
    if (std::string why = jog_refusal(argument, JogKind::incremental); !why.empty()) return {verb, {}, why};
  }
  if (argument.size() > hal::SampleLimits::argument_chars)
    return {verb, {}, fmt::format("argument of {} characters: at most {}", argument.size(),
                                  hal::SampleLimits::argument_chars)};
  return {verb, argument, {}};
}

bool stops_jog(const std::string& verb) {
  return verb == "estop" || verb == "abort" || verb == "pause" || verb == "disable" || verb == "reset";
}

}  // namespace nurbsd::web
