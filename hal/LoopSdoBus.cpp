#include "hal/LoopSdoBus.hpp"

#include <chrono>
#include <thread>

#include "hal/CanOpenIds.hpp"

namespace nurbsd::hal {

bool LoopSdoBus::offer(const CanFrame& frame) noexcept {
  if (frame.extended || frame.remote || frame.id <= cob::sdo_tx_base || frame.id > cob::sdo_tx_base + 0x7F) return false;
  (void)answers_.push(frame);  // full: the client has timed out on them already
  return true;
}

bool LoopSdoBus::receive(CanFrame& frame) {
  if (waiting_) {
    frame = *waiting_;
    waiting_.reset();
    return true;
  }
  return answers_.pop(frame);
}

bool LoopSdoBus::wait_readable(std::int64_t timeout_ns) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::nanoseconds(timeout_ns);
  CanFrame frame;
  while (!waiting_) {
    if (answers_.pop(frame)) {
      waiting_ = frame;
      break;
    }
    if (std::chrono::steady_clock::now() >= until) return false;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  return true;
}

}  // namespace nurbsd::hal
