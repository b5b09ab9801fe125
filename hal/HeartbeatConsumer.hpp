#pragma once
// CiA 301 heartbeat consumer: every watched node must send a heartbeat within its consumer time and
// stay Operational, or it is reported. Allocation-free after construction.
#include <array>
#include <cstdint>
#include <span>

#include "hal/CanFrame.hpp"
#include "hal/NmtMaster.hpp"

namespace nurbsd::hal {

class HeartbeatConsumer {
 public:
  struct Finding {
    enum class Kind { ok, silent, left_operational } kind = Kind::ok;
    std::uint8_t node = 0;
    NmtState state = NmtState::operational;  // for left_operational: the state the node reported
    std::int64_t silent_ns = 0;              // for silent: time since the last heartbeat (or since arm)
  };

  HeartbeatConsumer(std::span<const std::uint8_t> nodes, std::int64_t consumer_time_ns);

  // Starts the watch: a node not heard yet has one consumer time from `now_ns` to be heard; a node
  // heard before (on_frame() during start-up) keeps the time of its last heartbeat.
  void arm(std::int64_t now_ns);
  // true when `frame` was the heartbeat of a watched node, seen at `now_ns` (the master's clock, so that
  // the watch does not depend on how the bus stamps frames).
  bool on_frame(const CanFrame& frame, std::int64_t now_ns);
  // The first node that is overdue at `now_ns` or not Operational; kind ok when all are fine.
  Finding check(std::int64_t now_ns) const;
  std::int64_t consumer_time_ns() const { return consumer_time_ns_; }
  // After an NMT start to every node: their last heartbeats' states are stale; the next ones tell.
  void assume_operational();

 private:
  struct Watch {
    bool watched = false;
    bool heard = false;
    NmtState state = NmtState::operational;
    std::int64_t last_ns = 0;
  };
  std::array<Watch, 128> nodes_{};
  std::int64_t consumer_time_ns_;
};

}  // namespace nurbsd::hal
