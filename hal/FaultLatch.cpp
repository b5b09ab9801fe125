#include "hal/FaultLatch.hpp"

namespace nurbsd::hal {

bool FaultLatch::raise(const DriveFault& f) noexcept {
  int expected = free_state;
  if (!state_.compare_exchange_strong(expected, writing_state, std::memory_order_acq_rel)) return false;
  const std::uint32_t s = sequence_.load(std::memory_order_relaxed);
  sequence_.store(s + 1, std::memory_order_relaxed);
  std::atomic_thread_fence(std::memory_order_release);
  words_[0].store(std::int64_t(f.kind) | std::int64_t(f.node) << 8 | std::int64_t(f.emcy_code) << 16 |
                      std::int64_t(f.error_register) << 32,
                  std::memory_order_relaxed);
  words_[1].store(f.value, std::memory_order_relaxed);
  words_[2].store(f.limit, std::memory_order_relaxed);
  words_[3].store(f.cycle, std::memory_order_relaxed);
  sequence_.store(s + 2, std::memory_order_release);
  state_.store(latched_state, std::memory_order_release);
  return true;
}

DriveFault FaultLatch::get() const noexcept {
  while (true) {
    const std::uint32_t before = sequence_.load(std::memory_order_acquire);
    if (before & 1) continue;
    if (state_.load(std::memory_order_acquire) != latched_state) return {};
    const std::int64_t w0 = words_[0].load(std::memory_order_relaxed);
    DriveFault f;
    f.kind = DriveFault::Kind(w0 & 0xFF);
    f.node = std::uint8_t(w0 >> 8);
    f.emcy_code = std::uint16_t(w0 >> 16);
    f.error_register = std::uint8_t(w0 >> 32);
    f.value = words_[1].load(std::memory_order_relaxed);
    f.limit = words_[2].load(std::memory_order_relaxed);
    f.cycle = words_[3].load(std::memory_order_relaxed);
    std::atomic_thread_fence(std::memory_order_acquire);
    if (sequence_.load(std::memory_order_relaxed) == before) return f;
  }
}

void FaultLatch::clear() noexcept {
  int expected = latched_state;
  state_.compare_exchange_strong(expected, free_state, std::memory_order_acq_rel);
}

}  // namespace nurbsd::hal
