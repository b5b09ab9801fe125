#include "tools/nurbsd/BusSpec.hpp"

#include <net/if.h>

#include <stdexcept>

namespace nurbsd::daemon {

BusSpec BusSpec::parse(std::string_view text) {
  constexpr std::string_view socketcan = "socketcan:";
  if (text == "sim") return {Kind::sim, {}};
  if (text.starts_with(socketcan)) {
    const std::string_view iface = text.substr(socketcan.size());
    const bool plain = iface.find_first_of("/ \t") == std::string_view::npos;
    if (!iface.empty() && iface.size() < IFNAMSIZ && plain) return {Kind::socketcan, std::string(iface)};
  }
  throw std::invalid_argument("--bus '" + std::string(text) +
                              "': expected 'sim' or 'socketcan:IFACE' (a network interface name such as can0)");
}

std::string BusSpec::to_string() const { return kind == Kind::sim ? "sim" : "socketcan:" + interface; }

}  // namespace nurbsd::daemon
