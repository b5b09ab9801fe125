#pragma once
// The spindle: a CiA 402 drive in profile velocity mode (0x6060 = 3), cycled by the CANopen master
// beside the axes. RPDO1 carries controlword 0x6040 + target velocity 0x60FF, TPDO1 statusword 0x6041
// + velocity actual 0x606C, both on SYNC (the same frame layout as CSP's, CspPdo). The target is the
// commanded speed while the drive is in Operation enabled, else 0; a quick stop (every fault of the
// machine) ramps it down on the drive's quick-stop deceleration. Loop thread only, allocation-free.
#include <cstdint>

#include "hal/BusConfig.hpp"
#include "hal/Cia402StateMachine.hpp"
#include "hal/CspPdo.hpp"

namespace nurbsd::hal {

class SpindleDrive {
 public:
  explicit SpindleDrive(const SpindleMapping& mapping) : mapping_(mapping) {}

  std::uint8_t node() const { return mapping_.node; }
  void set_goal(Cia402StateMachine::Goal goal) { machine_.set_goal(goal); }
  Cia402StateMachine::Goal goal() const { return machine_.goal(); }
  void request_fault_reset() { machine_.request_fault_reset(); }

  void on_feedback(std::uint16_t statusword, std::int32_t velocity_actual);
  // Once per cycle, after the feedback: the controlword towards the goal.
  void update() { controlword_ = machine_.step(statusword_); }
  // This cycle's RPDO1 towards rpm (signed: negative counter-clockwise), limited to the maximum.
  CspCommand command(double rpm) const;

  bool heard() const { return heard_; }
  Cia402State state() const { return machine_.state(); }
  bool enabled() const { return machine_.state() == Cia402State::operation_enabled; }
  bool faulted() const;
  std::uint16_t statusword() const { return statusword_; }
  double actual_rpm() const { return velocity_actual_ / mapping_.counts_per_rpm; }

 private:
  SpindleMapping mapping_;
  Cia402StateMachine machine_;
  std::uint16_t statusword_ = 0;
  std::uint16_t controlword_ = 0;
  std::int32_t velocity_actual_ = 0;
  bool heard_ = false;
};

}  // namespace nurbsd::hal
