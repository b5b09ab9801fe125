#pragma once
// The --bus option: `sim` (simulated drives on the in-process bus) or `socketcan:IFACE`.
#include <string>
#include <string_view>

namespace nurbsd::daemon {

struct BusSpec {
  enum class Kind { sim, socketcan };
  Kind kind = Kind::sim;
  std::string interface;  // socketcan only

  // Throws std::invalid_argument saying what is expected.
  static BusSpec parse(std::string_view text);
  std::string to_string() const;
};

}  // namespace nurbsd::daemon
