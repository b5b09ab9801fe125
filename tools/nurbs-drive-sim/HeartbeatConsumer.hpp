#pragma once
// The heartbeat consumer of CiA 301 (object 0x1016), drive side: each entry names a producer (bits
// 16-23) and its consumer time in ms (bits 0-15); an entry with time 0 or node 0 / > 127 is unused.
// Monitoring of a producer starts with its first heartbeat; a gap longer than the consumer time is a
// heartbeat event (reported once; monitoring starts again with the next heartbeat). A boot-up message
// from the producer also ends its monitoring until its next heartbeat.
#include <array>
#include <cstdint>
#include <optional>

namespace nurbsd::drive_sim {

class HeartbeatConsumer {
 public:
  static constexpr std::size_t kEntries = 4;  // sub-indices 1..4 of 0x1016

  // The producer a 0x1016 entry names, if it is used.
  static std::optional<std::uint8_t> producer_of(std::uint32_t entry);
  static std::uint16_t time_ms_of(std::uint32_t entry) { return std::uint16_t(entry); }

  // Takes the entries as written (a change of an entry restarts its monitoring).
  void configure(std::size_t sub, std::uint32_t entry);
  // A heartbeat or boot-up (state 0) from `node`; true when that node is watched.
  bool on_heartbeat(std::uint8_t node, std::uint8_t state, std::int64_t now_ns);
  // The producer whose heartbeat is overdue at now_ns, if any (one per call).
  std::optional<std::uint8_t> expired(std::int64_t now_ns);
  void reset() { watches_ = {}; }

 private:
  struct Watch {
    std::uint8_t node = 0;
    std::int64_t time_ns = 0;
    bool active = false;
    std::int64_t last_ns = 0;
  };
  std::array<Watch, kEntries> watches_{};
};

}  // namespace nurbsd::drive_sim
