#include "tools/nurbs-drive-sim/HeartbeatConsumer.hpp"

namespace nurbsd::drive_sim {

std::optional<std::uint8_t> HeartbeatConsumer::producer_of(std::uint32_t entry) {
  const auto node = std::uint8_t(entry >> 16);
  if (time_ms_of(entry) == 0 || node == 0 || node > 127 || (entry >> 24) != 0) return std::nullopt;
  return node;
}

void HeartbeatConsumer::configure(std::size_t sub, std::uint32_t entry) {
  if (sub < 1 || sub > kEntries) return;
  Watch& w = watches_[sub - 1];
  const auto node = producer_of(entry);
  w = Watch{};
  if (!node) return;
  w.node = *node;
  w.time_ns = std::int64_t(time_ms_of(entry)) * 1'000'000;
}

bool HeartbeatConsumer::on_heartbeat(std::uint8_t node, std::uint8_t state, std::int64_t now_ns) {
  bool watched = false;
  for (Watch& w : watches_) {
    if (w.node != node || w.time_ns == 0) continue;
    watched = true;
    w.active = state != 0;  // a boot-up says the producer restarted: wait for its heartbeat
    w.last_ns = now_ns;
  }
  return watched;
}

std::optional<std::uint8_t> HeartbeatConsumer::expired(std::int64_t now_ns) {
  for (Watch& w : watches_) {
    if (w.active && now_ns - w.last_ns > w.time_ns) {
      w.active = false;
      return w.node;
    }
  }
  return std::nullopt;
}

}  // namespace nurbsd::drive_sim
