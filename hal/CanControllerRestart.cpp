#include "hal/CanControllerRestart.hpp"

#include <linux/can/netlink.h>
#include <linux/if_link.h>
#include <linux/netlink.h>
#include <linux/rtnetlink.h>
#include <net/if.h>
#include <sys/socket.h>
#include <unistd.h>

#include <fmt/format.h>

#include <cerrno>
#include <cstring>

namespace nurbsd::hal {

namespace {

struct Request {
  nlmsghdr header;
  ifinfomsg info;
  char attributes[128];
};

rtattr* add_attribute(nlmsghdr& header, int type, const void* data, std::size_t length) {
  auto* a = reinterpret_cast<rtattr*>(reinterpret_cast<char*>(&header) + NLMSG_ALIGN(header.nlmsg_len));
  a->rta_type = std::uint16_t(type);
  a->rta_len = std::uint16_t(RTA_LENGTH(length));
  if (length) std::memcpy(RTA_DATA(a), data, length);
  header.nlmsg_len = NLMSG_ALIGN(header.nlmsg_len) + RTA_ALIGN(a->rta_len);
  return a;
}

void close_nest(nlmsghdr& header, rtattr* nest) {
  nest->rta_len = std::uint16_t(reinterpret_cast<char*>(&header) + header.nlmsg_len - reinterpret_cast<char*>(nest));
}

// The kernel's answer to the request: 0, or a negative errno.
int ask_kernel(Request& request) {
  const int fd = socket(AF_NETLINK, SOCK_RAW | SOCK_CLOEXEC, NETLINK_ROUTE);
  if (fd < 0) return -errno;
  sockaddr_nl kernel{};
  kernel.nl_family = AF_NETLINK;
  int result = 0;
  if (sendto(fd, &request, request.header.nlmsg_len, 0, reinterpret_cast<sockaddr*>(&kernel), sizeof kernel) < 0) {
    result = -errno;
  } else {
    char answer[512];
    const ssize_t n = recv(fd, answer, sizeof answer, 0);
    const auto* h = reinterpret_cast<const nlmsghdr*>(answer);
    if (n < 0) {
      result = -errno;
    } else if (n >= ssize_t(sizeof(nlmsghdr)) && h->nlmsg_type == NLMSG_ERROR) {
      result = static_cast<const nlmsgerr*>(NLMSG_DATA(h))->error;
    }
  }
  close(fd);
  return result;
}

}  // namespace

CanRestartResult restart_can_controller(const std::string& interface) {
  const unsigned index = if_nametoindex(interface.c_str());
  if (index == 0) return {false, fmt::format("{}: no such interface", interface)};
  Request request{};
  request.header.nlmsg_len = NLMSG_LENGTH(sizeof(ifinfomsg));
  request.header.nlmsg_type = RTM_NEWLINK;
  request.header.nlmsg_flags = NLM_F_REQUEST | NLM_F_ACK;
  request.info.ifi_family = AF_UNSPEC;
  request.info.ifi_index = int(index);
  rtattr* link_info = add_attribute(request.header, IFLA_LINKINFO, nullptr, 0);
  add_attribute(request.header, IFLA_INFO_KIND, "can", 3);
  rtattr* data = add_attribute(request.header, IFLA_INFO_DATA, nullptr, 0);
  const std::uint32_t restart = 1;
  add_attribute(request.header, IFLA_CAN_RESTART, &restart, sizeof restart);
  close_nest(request.header, data);
  close_nest(request.header, link_info);

  const int error = ask_kernel(request);
  const std::string by_hand = fmt::format(
      "restart it with `ip link set {0} type can restart` as root, or let the kernel do it after bus off "
      "(`ip link set {0} type can restart-ms 100`)",
      interface);
  switch (-error) {
    case 0: return {true, fmt::format("{}: CAN controller restarted", interface)};
    case EPERM:
    case EACCES:
      return {false, fmt::format("{}: restarting the CAN controller needs CAP_NET_ADMIN; {}", interface, by_hand)};
    case EBUSY:
      return {false, fmt::format("{}: the controller is not bus off, or restart-ms is set and the kernel restarts "
                                 "it by itself; check the wiring and termination if it goes bus off again",
                                 interface)};
    case EOPNOTSUPP:
    case EINVAL:
      return {false, fmt::format("{}: not a CAN controller the kernel can restart (a virtual vcan has none)", interface)};
    default:
      return {false, fmt::format("{}: restart refused ({}); {}", interface, std::strerror(-error), by_hand)};
  }
}

}  // namespace nurbsd::hal
