#include "tools/nurbsd-web/RelayedCommand.hpp"

#include <algorithm>
#include <cctype>
#include <set>

#include <fmt/format.h>

#include "hal/dds/SampleCheck.hpp"
#include "tools/nurbsd/JogCommand.hpp"
#include "tools/nurbsd/MdiSession.hpp"
#include "tools/nurbsd/SpindleOverride.hpp"

namespace nurbsd::web {

namespace {

const std::set<std::string> relayed_verbs = {"load",  "start", "pause", "resume", "abort",         "reset",
                                             "override", "enable", "disable", "estop", "jog", "mdi", "home",
                                             "optional-stop", "spindle-override"};

// `home` takes nothing (every joint) or one axis or joint name, as the machine file spells it.
std::string home_refusal(const std::string& argument) {
  constexpr std::size_t longest = 64;
  const bool name = argument.size() <= longest && std::all_of(argument.begin(), argument.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
  if (name) return {};
  return fmt::format("home: '{}' is not an axis or joint name (up to {} letters, digits, '_' or '-'; nothing: every "
                     "joint)", argument.substr(0, longest), longest);
}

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
                                  "override, enable, disable, estop, jog, mdi, home, optional-stop, spindle-override)",
                                  verb)};
  if (verb == "mdi") return mdi(argument);
  if (verb == "home") {
    if (std::string why = home_refusal(argument); !why.empty()) return {verb, {}, why};
  }
  if (verb == "optional-stop" && argument != "on" && argument != "off")
    return {verb, {}, fmt::format("optional-stop takes on or off, not '{}'", argument.substr(0, 64))};
  if (verb == "spindle-override") {
    // The daemon's own reading of the percentage.
    if (const daemon::SpindleOverride p = daemon::SpindleOverride::parse(argument); !p.error.empty())
      return {verb, {}, p.error};
  }
  if (verb == "jog") {
    if (std::string why = jog_refusal(argument, JogKind::incremental); !why.empty()) return {verb, {}, why};
  }
  if (argument.size() > hal::SampleLimits::argument_chars)
    return {verb, {}, fmt::format("argument of {} characters: at most {}", argument.size(),
                                  hal::SampleLimits::argument_chars)};
  return {verb, argument, {}};
}

bool stops_jog(const std::string& verb) {
  // Homing moves the drives itself: a held jog goes first.
  return verb == "estop" || verb == "abort" || verb == "pause" || verb == "disable" || verb == "reset" || verb == "home";
}

}  // namespace nurbsd::web
