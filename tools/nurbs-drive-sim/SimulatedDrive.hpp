#pragma once
// One simulated CiA 402 servo drive on a CAN bus: NMT slave with heartbeat producer and consumer,
// SDO server, PDOs on SYNC, the drive state machine, cyclic synchronous position mode on a motor model
// with following error monitoring, profile velocity mode (a spindle: the motor ramps to the target
// velocity on the profile acceleration), EMCY, SYNC monitoring, the reaction to losing the master (0x6007)
// and the injectable faults.
//
// Losing the master - its heartbeat overdue (0x1016), SYNC overdue (when monitored), NMT Stopped or a
// reset communication while Operational - is a communication error: EMCY (0x8130 heartbeat, 0x8100
// SYNC), the NMT error behaviour of 0x1029, and the drive's abort connection option 0x6007 (fault,
// disable voltage or quick stop). A drive braking with no SYNC coming keeps braking on its own clock.
//
// On each SYNC the drive, in this order: takes the synchronous RPDO data received since the
// last SYNC, runs one interpolation period of the position loop, then sends its synchronous
// TPDOs sampled after that step.
#include <array>
#include <cstdint>
#include <memory>
#include <string_view>
#include <vector>

#include "hal/CanBus.hpp"
#include "tools/nurbs-drive-sim/Cia402StateMachine.hpp"
#include "tools/nurbs-drive-sim/DriveRecorder.hpp"
#include "tools/nurbs-drive-sim/DriveSettings.hpp"
#include "tools/nurbs-drive-sim/HeartbeatConsumer.hpp"
#include "tools/nurbs-drive-sim/HomingProcedure.hpp"
#include "tools/nurbs-drive-sim/MotorModel.hpp"
#include "tools/nurbs-drive-sim/NmtSlave.hpp"
#include "tools/nurbs-drive-sim/ObjectDictionary.hpp"
#include "tools/nurbs-drive-sim/PdoMapping.hpp"
#include "tools/nurbs-drive-sim/SdoServer.hpp"

namespace nurbsd::drive_sim {

class SimulatedDrive {
 public:
  static constexpr unsigned kPdoCount = 4;
  // EMCY error codes (CiA 301 / CiA 402) the drive raises by itself.
  static constexpr std::uint16_t kEmcyFollowingError = 0x8611;
  static constexpr std::uint16_t kEmcyPdoLength = 0x8210;
  static constexpr std::uint16_t kEmcyHeartbeat = 0x8130;  // life guard or heartbeat error
  static constexpr std::uint16_t kEmcySyncLoss = 0x8100;   // communication, generic: SYNC overdue

  // recorder may be null. The drive sends on bus; frames reach it through handle().
  SimulatedDrive(const DriveSettings& settings, hal::CanBus& bus, DriveRecorder* recorder);
  SimulatedDrive(const SimulatedDrive&) = delete;
  SimulatedDrive& operator=(const SimulatedDrive&) = delete;

  // Power on: initialise and send the boot-up message.
  void power_on(std::int64_t now_ns);
  // One frame from the bus.
  void handle(const hal::CanFrame& frame, std::int64_t now_ns);
  // Time-driven work: heartbeat, event-driven TPDOs, SDO transfer time-out.
  void tick(std::int64_t now_ns);

  std::uint8_t node_id() const { return dictionary_.node_id(); }
  const ObjectDictionary& dictionary() const { return dictionary_; }
  Cia402State state() const { return machine_.state(); }
  int last_transition() const { return machine_.last_transition(); }
  NmtState nmt_state() const { return nmt_.state(); }
  std::uint64_t sync_count() const { return sync_count_; }
  double motor_position() const { return motor_.position(); }

 private:
  struct PendingRpdo {
    std::array<std::uint8_t, 8> data{};
    std::uint8_t dlc = 0;
    bool waiting = false;
  };

  void install_behaviour();
  void reset(NmtReset kind, std::int64_t now_ns);
  void on_sync(const hal::CanFrame& frame);
  void on_rpdo(unsigned number, const hal::CanFrame& frame);
  void on_controlword();
  void after_state_change(Cia402State before);
  void step_motion(double dt);
  void raise_fault(std::uint16_t emcy_code);
  void clear_fault();
  void send_emcy(std::uint16_t code, std::uint8_t error_register);
  void send_tpdo(PdoMapping& pdo);
  void apply_scheduled_faults();
  void publish();
  double interpolation_period_s() const;
  std::int32_t reported_position() const;
  void send(const hal::CanFrame& frame);
  // A communication error: EMCY, the NMT error behaviour (0x1029) and the CiA 402 reaction (0x6007).
  void lose_connection(std::uint16_t emcy_code, const char* event, std::uint8_t producer);
  void apply_abort_connection(std::uint16_t emcy_code);
  // The drive leaves Operation enabled by its own quick stop (its input, STO): no fault.
  void quick_stop_by_itself();
  void watch_sync(std::int64_t now_ns);
  void record(const char* event, std::string_view detail = {});
  bool in_homing_mode() const;
  // Controlword bit 4 in homing mode: its rising edge in Operation enabled starts, its fall interrupts.
  void on_homing_start_bit(std::uint16_t controlword, std::uint16_t previous);

  DriveSettings settings_;
  hal::CanBus& bus_;
  DriveRecorder* recorder_;
  ObjectDictionary dictionary_;
  std::vector<std::unique_ptr<PdoMapping>> rpdos_;
  std::vector<std::unique_ptr<PdoMapping>> tpdos_;
  std::array<PendingRpdo, kPdoCount> pending_{};
  SdoServer sdo_;
  NmtSlave nmt_;
  Cia402StateMachine machine_;
  MotorModel motor_;
  HomingProcedure homing_;
  LimitSwitches switches_;
  HeartbeatConsumer consumer_;
  std::int64_t last_sync_ns_ = 0;
  bool sync_monitored_ = false;  // from the first SYNC in Operational until a SYNC loss or reset
  std::int64_t last_motion_ns_ = 0;
  std::int32_t last_target_ = 0;  // for the record
  std::uint16_t previous_controlword_ = 0;
  std::uint64_t sync_count_ = 0;
  std::int64_t now_ns_ = 0;
  double position_demand_ = 0;  // what the position loop follows; the actual position when not following
  double following_error_time_s_ = 0;
  bool following_error_exceeded_ = false;
  bool applying_rpdo_ = false;
  std::int64_t recorded_velocity_ = 0;  // the last target velocity recorded (changes only are)
};

}  // namespace nurbsd::drive_sim
