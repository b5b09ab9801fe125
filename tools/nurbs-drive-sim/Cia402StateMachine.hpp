#pragma once
// The drive state machine of CiA 402-2 §8.1 (IEC 61800-7-201): states, the device control
// commands decoded from the controlword 0x6040, the numbered transitions 0..16, and the
// state bits of the statusword 0x6041. Apart from the master's hal/Cia402State on purpose, though
// the states and their names are the same: the simulated drive is the independent peer the master
// is tested against (tests/vcan master_vs_drive_sim, the daemon's --bus sim), and a table shared by
// both would let one wrong bit pass on both sides.
#include <cstdint>

namespace nurbsd::drive_sim {

enum class Cia402State {
  not_ready_to_switch_on,
  switch_on_disabled,
  ready_to_switch_on,
  switched_on,
  operation_enabled,
  quick_stop_active,
  fault_reaction_active,
  fault,
};

const char* to_string(Cia402State state);

// Device control commands (CiA 402-2 table "Command coding").
enum class Cia402Command { none, shutdown, switch_on, enable_operation, disable_voltage, quick_stop, fault_reset };

// Decodes a controlword; previous is the controlword before, for the fault reset edge (bit 7).
Cia402Command decode_controlword(std::uint16_t controlword, std::uint16_t previous);

class Cia402StateMachine {
 public:
  Cia402State state() const { return state_; }
  // Transition number of the last change (0..16), for logs and tests.
  int last_transition() const { return last_transition_; }

  // Transitions 0 and 1: self-test and initialisation done.
  void power_on();
  // A controlword written by the master. stay_in_quick_stop: quick stop option code 5..8, where
  // the drive stays in quick stop active and may go back to operation enabled (transition 16).
  void command(Cia402Command command, bool stay_in_quick_stop);
  // Transition 13: a fault was detected (from any state but fault reaction active and fault).
  void fault_detected();
  // Transition 14: the fault reaction finished.
  void fault_reaction_done();
  // Transition 12 automatic: the quick stop ramp finished with option code 1..4.
  void quick_stop_done();

  // The state bits 0..6 of the statusword (bit 4 voltage enabled, bit 5 quick stop inactive).
  std::uint16_t statusword_bits() const;
  // Whether the drive applies torque to the motor in this state.
  bool drive_enabled() const;

 private:
  void go(Cia402State state, int transition);

  Cia402State state_ = Cia402State::not_ready_to_switch_on;
  int last_transition_ = -1;
};

}  // namespace nurbsd::drive_sim
