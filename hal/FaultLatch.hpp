#pragma once
// The machine's first fault, latched for every thread without a lock: any thread may raise one (the
// first wins; later ones are dropped until clear()), any thread may read it at any time. The real-time
// loop raises and reads it every cycle, so both are wait-free for writers and allocation-free; a reader
// retries only while a writer is between its two sequence stores (a few stores).
#include <array>
#include <atomic>
#include <cstdint>

#include "hal/DriveFault.hpp"

namespace nurbsd::hal {

class FaultLatch {
 public:
  // True when `fault` is now the latched one (nothing was latched before).
  bool raise(const DriveFault& fault) noexcept;
  bool latched() const noexcept { return state_.load(std::memory_order_acquire) == latched_state; }
  // The latched fault; kind none when nothing is latched.
  DriveFault get() const noexcept;
  // Forget the latched fault (a reset). A raise racing with it may win afterwards.
  void clear() noexcept;

 private:
  static constexpr int free_state = 0, writing_state = 1, latched_state = 2;
  std::atomic<int> state_{free_state};
  std::atomic<std::uint32_t> sequence_{0};  // odd while the words are written
  std::array<std::atomic<std::int64_t>, 4> words_{};
};

static_assert(std::atomic<std::int64_t>::is_always_lock_free && std::atomic<int>::is_always_lock_free);

}  // namespace nurbsd::hal
