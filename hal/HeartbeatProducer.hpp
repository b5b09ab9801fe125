#pragma once
// The master's own CiA 301 heartbeat (0x700 + its node-ID, state Operational), sent from the real-time
// loop: when the loop dies or hangs (kill -9, SIGSTOP, a crash), the heartbeat stops with it and every
// drive's consumer (0x1016) stops the drive by itself. Allocation-free.
#include <cstdint>

#include "hal/CanFrame.hpp"

namespace nurbsd::hal {

class HeartbeatProducer {
 public:
  HeartbeatProducer(std::uint8_t node, std::int64_t period_ns) : node_(node), period_ns_(period_ns) {}

  // True when a heartbeat is due at now_ns (the first one at once); the next is due a period later,
  // on the producer's own grid (after a stall, a period from now rather than a burst).
  bool due(std::int64_t now_ns);
  CanFrame frame() const;
  std::uint64_t sent() const { return sent_; }

 private:
  std::uint8_t node_;
  std::int64_t period_ns_;
  std::int64_t next_ns_ = 0;
  bool started_ = false;
  std::uint64_t sent_ = 0;
};

}  // namespace nurbsd::hal
