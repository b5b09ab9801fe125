#pragma once
// One simulated CiA 402 servo drive on a CAN bus: NMT slave with heartbeat, SDO server, PDOs on
// SYNC, the drive state machine, cyclic synchronous position mode on a motor model with
// following error monitoring, profile velocity mode (a spindle: the motor ramps to the target
// velocity on the profile acceleration), EMCY, and the injectable faults.
//
// On each SYNC the drive, in this order: takes the synchronous RPDO data received since the
// last SYNC, runs one interpolation period of the position loop, then sends its synchronous
// TPDOs sampled after that step.
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "hal/CanBus.hpp"
#include "tools/nurbs-drive-sim/Cia402StateMachine.hpp"
#include "tools/nurbs-drive-sim/DriveRecorder.hpp"
#include "tools/nurbs-drive-sim/DriveSettings.hpp"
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
