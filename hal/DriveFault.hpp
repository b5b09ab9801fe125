#pragma once
// Why the master stopped the machine: the first fault it saw, with the node and the evidence.
#include <cstdint>
#include <string>

namespace nurbsd::hal {

struct DriveFault {
  enum class Kind {
    none,
    heartbeat_lost,       // value: ns since the last heartbeat
    left_operational,     // value: the NMT state the node reported
    emergency,            // emcy_code, error_register
    drive_fault,          // statusword shows Fault / Fault reaction active; value: statusword
    following_error,      // value: |actual - target| in counts
    gantry_skew,          // two drives of one joint apart; value: the skew in counts of `node`
    bus_off,
    target_out_of_range,  // value: the drive index; the joint target does not fit INTEGER32 counts
    send_failed,          // the bus refused SYNC or RPDO frames; value: frames refused
    left_operation_enabled,  // no fault bit, yet not Operation enabled (drive-side quick stop, STO); value: statusword
    tpdo_missing,         // value: cycles without the drive's TPDO1
    position_jump,        // value: |change| in counts between two TPDOs; limit: what the drive's 0x607F allows
    setpoints_starved,    // the planner left the queue empty while following; value: cycles
    planner_deadline,     // the planning thread made no progress; value: ns since it last did
    planner_failed,       // the planner threw (the daemon has its message)
    kinematics_failed,    // the inverse kinematics refused a setpoint (the daemon has the pose)
    emergency_stop,       // the operator's e-stop
  };
  Kind kind = Kind::none;
  std::uint8_t node = 0;
  std::uint16_t emcy_code = 0;
  std::uint8_t error_register = 0;
  std::int64_t value = 0;
  std::int64_t cycle = 0;  // the cycle it was detected in
  std::int64_t limit = 0;  // what value was checked against, where there is one
};

const char* to_string(DriveFault::Kind kind);
// The planner still runs after this fault, so it can stop every drive along the path (the other drives
// stay enabled while it does); otherwise every drive stops on its quick-stop ramp.
bool planner_can_stop(DriveFault::Kind kind);
// "node 3: EMCY 0x8611 Following error (error register 0x20) in cycle 1234" (allocates: not for the loop).
std::string describe(const DriveFault& fault);

}  // namespace nurbsd::hal
