#pragma once
// Every drive of the machine through its CiA 402 state machine, in joint space: holds target = actual
// while enabling, maps joint targets to counts once all are enabled, and watches each drive: following
// error, gantry skew, a drive leaving Operation enabled (with or without its fault bit), TPDOs that stop
// coming, a position actual that moves more in one cycle than the drive's velocity limit allows. The
// first fault latches and stops every drive: along the path when the controller can still give one
// (the other drives keep following it to rest, then are quick-stopped), else at once on their
// quick-stop ramps. Nothing is enabled again before reset_faults() and enable(). No CAN here
// (CanOpenMaster carries the frames); allocation-free after construction.
#include <array>
#include <cstdint>
#include <vector>

#include "hal/BusConfig.hpp"
#include "hal/Cia402StateMachine.hpp"
#include "hal/CspPdo.hpp"
#include "hal/CycleInterface.hpp"
#include "hal/DriveFault.hpp"

namespace nurbsd::hal {

class Cia402Master {
 public:
  // The TPDO answering SYNC n reports the position after the target sent before SYNC n-1 was applied
  // (targets take effect on the SYNC after they arrive): compare against the target two sends back.
  static constexpr std::size_t following_error_lag = 2;
  // Cycles a drive may stay in Fault after a fault reset before it counts as a new fault.
  static constexpr int fault_reset_grace_cycles = 100;
  // A stop along the path that has not come to rest after this many seconds becomes a quick stop.
  static constexpr double path_stop_timeout_s = 5.0;

  explicit Cia402Master(const BusConfig& config);

  void enable();      // walk every drive to Operation enabled
  void quick_stop();  // controlled stop on every drive (the drives brake on their quick-stop ramp)
  void disable();     // disable voltage
  // Clears the latched fault and resets drive faults with a controlword bit 7 edge; enable() afterwards.
  void reset_faults();

  void on_feedback(std::size_t drive, std::uint16_t statusword, std::int32_t position_actual);
  // Before the controller: state machines, fault watch, joint actual; target = actual unless enabled.
  void update(std::int64_t cycle);
  // After the controller: the controlword and target of every drive for this cycle's RPDOs.
  void finish(std::int64_t cycle);
  // Latches the first fault and stops every drive (along the path when the controller said it can and
  // the fault leaves the planner running); later faults are ignored until reset_faults().
  void raise(const DriveFault& fault);
  bool stopping_on_path() const { return io_.stopping_on_path; }
  // Joints that move together mechanically (a dual-motor gantry's Y1 and Y2): group[j] is the same for
  // them. A fault on a drive of a group with more than one drive stops every drive at once, never along
  // the path. Default: every joint alone. Before the loop runs.
  void set_joint_groups(const std::vector<int>& group);

  // Homing (Cia402Homing): drives of `hold` (bit = drive index) run a homing of their own: their
  // following error and position jumps are not watched and no joint target is followed (the
  // controller holds); those of `start` also get controlword bit 4 (homing operation start).
  void set_homing(std::uint64_t hold, std::uint64_t start);

  JointIo& joints() { return io_; }
  const DriveFault& fault() const { return fault_; }
  bool faulted() const { return fault_.kind != DriveFault::Kind::none; }
  bool all_enabled() const;

  std::size_t drive_count() const { return drives_.size(); }
  std::uint8_t node(std::size_t drive) const { return config_.drives[drive].node; }
  // The drive index of a node id, or -1.
  int drive_of_node(std::uint8_t node) const { return drive_of_node_[node & 0x7F]; }
  Cia402State state(std::size_t drive) const { return drives_[drive].machine.state(); }
  const CspCommand& command(std::size_t drive) const { return drives_[drive].command; }
  bool heard(std::size_t drive) const { return drives_[drive].heard; }
  std::uint16_t statusword(std::size_t drive) const { return drives_[drive].statusword; }
  std::int32_t position_actual(std::size_t drive) const { return drives_[drive].actual; }

 private:
  struct Drive {
    Cia402StateMachine machine;
    std::uint16_t statusword = 0;
    std::int32_t actual = 0;
    bool heard = false;   // at least one TPDO
    bool fresh = false;   // a TPDO this cycle
    CspCommand command;
    std::array<std::int32_t, 4> sent{};  // last targets sent, ring
    std::uint64_t sends = 0;
    std::uint64_t enabled_sends = 0;     // targets sent while in Operation enabled, in a row
    int resetting = 0;                   // cycles of fault-reset grace left
    bool reached_enabled = false;        // in Operation enabled since the goal became operation_enabled
    int silent_cycles = 0;               // cycles since the last TPDO, or since a fault reset: its timeout
    int unheard_cycles = 0;              // cycles since the last TPDO, whatever came between: the jump check's
    std::int64_t jump = 0;               // the largest implausible change a TPDO brought this cycle
    std::int32_t step_limit = 0;         // counts per cycle the drive's velocity limit allows; 0: unchecked
  };
  void set_goal(Cia402StateMachine::Goal goal);
  void watch_feedback(std::size_t d, std::int64_t cycle);
  // A stop along the path ends (the controller says the path is at rest, or it took too long).
  void watch_path_stop(std::int64_t cycle);
  void watch_following_error(std::size_t d, std::int64_t cycle);
  // Two motors of one joint (dual-motor gantry) must stand together within the following error window.
  void watch_gantry_skew(std::int64_t cycle);

  BusConfig config_;
  std::vector<Drive> drives_;
  std::array<int, 128> drive_of_node_{};
  std::vector<double> actual_;
  std::vector<double> target_;
  std::vector<int> drives_per_joint_;
  std::vector<int> group_of_joint_;
  std::vector<int> first_drive_of_joint_;
  std::vector<int> drives_per_group_;  // by the joint's group
  JointIo io_;
  DriveFault fault_;
  std::int64_t path_stop_cycles_left_ = 0;
  std::uint64_t homing_hold_ = 0;
  std::uint64_t homing_start_ = 0;
  bool homing(std::size_t drive) const { return drive < 64 && (homing_hold_ >> drive) & 1u; }
};

}  // namespace nurbsd::hal
