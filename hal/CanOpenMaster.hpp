#pragma once
// The cyclic CANopen master: the CycleHardware the real-time loop drives. read() takes the frames that
// arrived (TPDO1 feedback, heartbeats, EMCY, error frames), write() sends SYNC, one RPDO1 per drive and
// the master's own heartbeat (which the drives consume: they stop by themselves when it stops).
// Beside the axes it cycles the spindle drive (SpindleDrive, its RPDO1/TPDO1 every few SYNCs) and
// the I/O node's outputs (an asynchronous RPDO1 when they change). Start-up configuration (SDO, NMT) is done before, by bring_up_drives(). Allocation- and lock-free
// per cycle on SocketCanBus; requests and reports cross threads through atomics, the first fault
// through a FaultLatch that any thread may raise.
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>

#include "hal/BusConfig.hpp"
#include "hal/AuxiliaryIo.hpp"
#include "hal/CanBus.hpp"
#include "hal/Cia402Master.hpp"
#include "hal/CycleInterface.hpp"
#include "hal/DriveFault.hpp"
#include "hal/EmcyConsumer.hpp"
#include "hal/FaultLatch.hpp"
#include "hal/HeartbeatConsumer.hpp"
#include "hal/HeartbeatProducer.hpp"
#include "hal/LoopSdoBus.hpp"
#include "hal/SpindleDrive.hpp"
#include "hal/SyncProducer.hpp"

namespace nurbsd::hal {

class CanOpenMaster final : public CycleHardware {
 public:
  CanOpenMaster(CanBus& bus, const BusConfig& config);

  // Heartbeats that start-up (bring_up_drives) consumed: the watch counts from them, not from the
  // first cycle. Before the loop starts.
  void seed_heartbeats(std::span<const CanFrame> heartbeats);
  // Joints that move together mechanically (see Cia402Master::set_joint_groups). Before the loop starts.
  void set_joint_groups(const std::vector<int>& group) { drives_.set_joint_groups(group); }

  void read(const CycleContext& context) noexcept override;
  void write(const CycleContext& context) noexcept override;
  JointIo& joints() noexcept override { return drives_.joints(); }
  // The spindle and the outputs: the controller writes its commands in its update, between read()
  // and write(). Loop thread.
  AuxiliaryIo& auxiliary() noexcept { return aux_; }

  // From any thread; acted on at the next cycle.
  void request_enable() { requests_.fetch_or(enable_bit); }
  void request_quick_stop() { requests_.fetch_or(quick_stop_bit); }
  void request_disable() { requests_.fetch_or(disable_bit); }
  void request_fault_reset() { requests_.fetch_or(fault_reset_bit); }
  // Spindle to 0 and every output off (a job dropped before its end).
  void request_auxiliary_stop() { requests_.fetch_or(auxiliary_stop_bit); }

  // From any thread: the spindle and outputs as the last cycle sent and heard them.
  struct AuxiliaryReport {
    bool has_spindle = false;
    double spindle_commanded_rpm = 0.0;  // sent to the drive (0 while it is not enabled or a fault stops it)
    double spindle_actual_rpm = 0.0;
    bool spindle_enabled = false;
    std::uint8_t outputs = 0;            // last sent to the I/O node
  };
  AuxiliaryReport auxiliary_report() const;
  // E-stop: latched as a fault (DriveFault::Kind::emergency_stop) in the shared latch at once; the next
  // cycle's RPDOs already carry every drive's quick stop (never a stop along the path: planner_can_stop).
  // The request bit latches it again after a reset taken in that same cycle, which must not clear it.
  // Lock-free: any thread, a signal handler.
  void request_emergency_stop() noexcept {
    requests_.fetch_or(emergency_stop_bit);
    latch_.raise({DriveFault::Kind::emergency_stop});
  }

  // From any thread: the drives that home (Cia402Master::set_homing), acted on at the next cycle.
  void request_homing(std::uint64_t hold, std::uint64_t start) {
    homing_hold_.store(hold, std::memory_order_relaxed);
    homing_start_.store(start, std::memory_order_relaxed);
  }
  // For one SdoClient at a time while the loop runs (homing): SDO answers reach it through the loop.
  CanBus& sdo_bus() { return sdo_bus_; }

  // From any thread: true once a fault stopped the machine; fault() is then stable until a reset.
  bool has_fault() const { return latch_.latched(); }
  DriveFault fault() const { return latch_.get(); }
  // From any thread, the real-time one included (lock- and allocation-free): a fault outside the
  // drives (planner, setpoint queue, kinematics). The loop stops every drive at its next cycle.
  void raise(const DriveFault& fault) noexcept { latch_.raise(fault); }
  FaultLatch& faults() noexcept { return latch_; }
  // A stop along the path after a fault is still running.
  bool stopping_on_path() const { return stopping_on_path_.load(std::memory_order_relaxed); }
  bool enabled() const { return enabled_.load(std::memory_order_relaxed); }
  // Every drive has reported its position (TPDO1) at least once: the joints' actual values are real.
  bool heard_all() const { return heard_all_.load(std::memory_order_acquire); }
  // Error warning / passive are reported here; bus off also faults.
  BusState bus_state() const { return bus_.state(); }

  // Loop-thread view (tests, diagnostics after stop).
  const Cia402Master& drives() const { return drives_; }
  const SyncProducer& sync() const { return sync_; }
  std::uint64_t frames_received() const { return frames_received_; }

 private:
  static constexpr int enable_bit = 1, quick_stop_bit = 2, disable_bit = 4, fault_reset_bit = 8, emergency_stop_bit = 16,
                       auxiliary_stop_bit = 32;
  // The outputs go out again this often when they do not change (a node that rebooted gets them back).
  static constexpr int outputs_refresh_cycles = BusConfig::io_refresh_cycles;
  void dispatch(const CanFrame& frame, const CycleContext& context);
  void apply_requests(const CycleContext& context);
  void raise_in_loop(const DriveFault& fault);
  // The drives' fault and the latch agree: a fault raised elsewhere stops the drives, theirs is published.
  void sync_fault();
  void update_spindle(const CycleContext& context);
  std::uint64_t send_auxiliary(const CycleContext& context);

  CanBus& bus_;
  BusConfig config_;
  Cia402Master drives_;
  std::optional<SpindleDrive> spindle_;
  AuxiliaryIo aux_;
  int outputs_age_ = outputs_refresh_cycles;  // cycles since the outputs were last sent
  std::optional<std::uint8_t> outputs_sent_;
  HeartbeatConsumer heartbeat_;
  EmcyConsumer emcy_;
  SyncProducer sync_;
  HeartbeatProducer heartbeat_out_;
  std::size_t max_frames_per_cycle_;
  bool armed_ = false;
  std::uint64_t frames_received_ = 0;
  std::uint64_t refused_in_a_row_ = 0;
  std::atomic<int> requests_{0};
  FaultLatch latch_;
  std::atomic<bool> enabled_{false};
  std::atomic<bool> heard_all_{false};
  std::atomic<bool> stopping_on_path_{false};
  LoopSdoBus sdo_bus_;
  std::atomic<std::uint64_t> homing_hold_{0};
  std::atomic<std::uint64_t> homing_start_{0};
  // A drive whose TPDOs stopped may not hear its RPDOs either: NMT Stop makes it react by itself (0x6007).
  std::uint8_t nmt_stop_node_ = 0;
  std::atomic<double> spindle_commanded_{0.0}, spindle_actual_{0.0};
  std::atomic<bool> spindle_enabled_{false};
  std::atomic<std::uint8_t> outputs_{0};
};

}  // namespace nurbsd::hal
