#pragma once
// Restarting a CAN controller after bus off, as `ip link set IFACE type can restart` does (netlink
// RTM_NEWLINK, IFLA_CAN_RESTART). The kernel allows it with CAP_NET_ADMIN, for a real controller that is
// bus off and has no automatic restart (restart-ms); otherwise the result says what to do instead.
// Not for the real-time path: it makes a netlink socket and waits for the kernel's answer.
#include <string>

namespace nurbsd::hal {

struct CanRestartResult {
  bool restarted = false;
  std::string message;  // what happened, or what the operator has to do
};

CanRestartResult restart_can_controller(const std::string& interface);

}  // namespace nurbsd::hal
