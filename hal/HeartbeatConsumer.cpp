#include "hal/HeartbeatConsumer.hpp"

namespace nurbsd::hal {

HeartbeatConsumer::HeartbeatConsumer(std::span<const std::uint8_t> nodes, std::int64_t consumer_time_ns)
    : consumer_time_ns_(consumer_time_ns) {
  for (auto n : nodes) nodes_[n & 0x7F].watched = true;
}

void HeartbeatConsumer::arm(std::int64_t now_ns) {
  for (auto& w : nodes_) {
    if (!w.heard) w.last_ns = now_ns;
  }
}

bool HeartbeatConsumer::on_frame(const CanFrame& frame, std::int64_t now_ns) {
  const auto hb = decode_heartbeat(frame);
  if (!hb || !nodes_[hb->node].watched) return false;
  auto& w = nodes_[hb->node];
  w.heard = true;
  w.state = hb->state;
  w.last_ns = now_ns;
  return true;
}

void HeartbeatConsumer::assume_operational() {
  for (auto& w : nodes_) w.state = NmtState::operational;
}

HeartbeatConsumer::Finding HeartbeatConsumer::check(std::int64_t now_ns) const {
  for (std::size_t n = 1; n < nodes_.size(); ++n) {
    const auto& w = nodes_[n];
    if (!w.watched) continue;
    if (now_ns - w.last_ns > consumer_time_ns_)
      return {Finding::Kind::silent, std::uint8_t(n), w.state, now_ns - w.last_ns};
    if (w.heard && w.state != NmtState::operational)
      return {Finding::Kind::left_operational, std::uint8_t(n), w.state, 0};
  }
  return {};
}

}  // namespace nurbsd::hal
