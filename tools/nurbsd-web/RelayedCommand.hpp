#pragma once
// What the pendant relays to a daemon, and the shape of each argument it can judge without the
// daemon: the verb is one of the daemon's, a jog's argument parses (daemon::parse_jog), an MDI
// text is lines of printable text within the command's size, `home` names one axis or joint (or
// none), `optional-stop` is on or off, `spindle-override` a percentage the daemon's own
// SpindleOverride::parse takes (50 to 120). Everything else (state, limits,
// reach, the G-code itself) is the daemon's to judge, and its reply says why.
#include <string>

namespace nurbsd::web {

struct RelayedCommand {
  std::string verb;
  std::string argument;  // as the daemon takes it (MDI lines joined by '|')
  std::string error;     // why not relayed; empty when it may be
};

enum class JogKind { incremental, continuous };

// `argument` as the page sent it (MDI: lines separated by newlines).
RelayedCommand relayed_command(const std::string& verb, const std::string& argument);
// "" when `argument` is a jog of that kind, else why not.
std::string jog_refusal(const std::string& argument, JogKind kind);
// Stops motion, so any jog this pendant holds for the machine is let go first.
bool stops_jog(const std::string& verb);

}  // namespace nurbsd::web
