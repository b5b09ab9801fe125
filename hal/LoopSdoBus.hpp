#pragma once
// The bus an SdoClient uses while the real-time loop owns the CAN socket (homing runs then): requests
// go straight out on the bus (a send is one write(2), safe beside the loop's), answers (COB-ID
// 0x581..0x5FF) are handed over by the loop's receive through a lock-free queue. One SDO client at
// a time; the loop side never blocks or allocates.
#include <optional>

#include "hal/CanBus.hpp"
#include "hal/SpscQueue.hpp"

namespace nurbsd::hal {

class LoopSdoBus final : public CanBus {
 public:
  explicit LoopSdoBus(CanBus& bus) : bus_(bus), answers_(64) {}

  // Loop side: true when `frame` is an SDO answer (kept, or dropped when nobody reads them).
  bool offer(const CanFrame& frame) noexcept;

  bool send(const CanFrame& frame) override { return bus_.send(frame); }
  bool receive(CanFrame& frame) override;
  bool wait_readable(std::int64_t timeout_ns) override;
  BusState state() const override { return bus_.state(); }
  std::string name() const override { return bus_.name() + " (SDO beside the real-time loop)"; }

 private:
  CanBus& bus_;
  SpscQueue<CanFrame> answers_;
  std::optional<CanFrame> waiting_;  // taken by wait_readable, not yet received
};

}  // namespace nurbsd::hal
