#include "hal/HeartbeatProducer.hpp"

#include "hal/CanOpenIds.hpp"
#include "hal/NmtMaster.hpp"

namespace nurbsd::hal {

bool HeartbeatProducer::due(std::int64_t now_ns) {
  if (started_ && now_ns < next_ns_) return false;
  next_ns_ = started_ && now_ns - next_ns_ < period_ns_ ? next_ns_ + period_ns_ : now_ns + period_ns_;
  started_ = true;
  ++sent_;
  return true;
}

CanFrame HeartbeatProducer::frame() const {
  CanFrame f;
  f.id = cob::heartbeat_base + node_;
  f.dlc = 1;
  f.data[0] = std::uint8_t(NmtState::operational);
  return f;
}

}  // namespace nurbsd::hal
