#pragma once
// The NMT slave of CiA 301 §7.3.2: the node's communication state, the commands of the NMT
// master (COB-ID 0x000), the boot-up message and the heartbeat producer (0x700+node, 0x1017).
#include <cstdint>
#include <optional>

#include "hal/CanFrame.hpp"

namespace nurbsd::drive_sim {

// Values as the heartbeat carries them.
enum class NmtState : std::uint8_t { initialising = 0x00, stopped = 0x04, operational = 0x05, pre_operational = 0x7F };

// What the node has to do after an NMT command beyond changing state.
enum class NmtReset { none, application, communication };

class NmtSlave {
 public:
  explicit NmtSlave(std::uint8_t node_id) : node_id_(node_id) {}

  NmtState state() const { return state_; }
  std::uint32_t error_control_id() const { return 0x700u + node_id_; }

  // Initialisation finished: enter pre-operational and announce it. Returns the boot-up frame.
  hal::CanFrame boot(std::int64_t now_ns);
  // Applies an NMT command frame (COB-ID 0) addressed to this node or to all.
  NmtReset handle(const hal::CanFrame& command);
  // The heartbeat due at now_ns for a producer time of period_ms (0 = off), if any.
  std::optional<hal::CanFrame> heartbeat(std::int64_t now_ns, std::uint16_t period_ms);
  // The node's own change of state (the error behaviour 0x1029 after a communication error).
  void enter(NmtState state) { state_ = state; }
  // A changed producer time starts its period afresh (CiA 301: takes effect at once).
  void restart_heartbeat(std::int64_t now_ns) { last_heartbeat_ns_ = now_ns; }

 private:
  hal::CanFrame state_frame() const;

  std::uint8_t node_id_;
  NmtState state_ = NmtState::initialising;
  std::int64_t last_heartbeat_ns_ = 0;
};

}  // namespace nurbsd::drive_sim
