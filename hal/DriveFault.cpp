#include "hal/DriveFault.hpp"

#include <fmt/format.h>

#include "hal/Cia402State.hpp"
#include "hal/EmcyConsumer.hpp"
#include "hal/NmtMaster.hpp"

namespace nurbsd::hal {

const char* to_string(DriveFault::Kind kind) {
  switch (kind) {
    case DriveFault::Kind::none: return "no fault";
    case DriveFault::Kind::heartbeat_lost: return "heartbeat lost";
    case DriveFault::Kind::left_operational: return "left NMT Operational";
    case DriveFault::Kind::emergency: return "emergency";
    case DriveFault::Kind::drive_fault: return "drive fault";
    case DriveFault::Kind::following_error: return "following error";
    case DriveFault::Kind::gantry_skew: return "gantry skew";
    case DriveFault::Kind::bus_off: return "CAN bus off";
    case DriveFault::Kind::target_out_of_range: return "target out of range";
    case DriveFault::Kind::send_failed: return "CAN send failed";
    case DriveFault::Kind::left_operation_enabled: return "left Operation enabled";
    case DriveFault::Kind::tpdo_missing: return "no TPDO";
    case DriveFault::Kind::position_jump: return "implausible position";
    case DriveFault::Kind::setpoints_starved: return "setpoint queue starved";
    case DriveFault::Kind::planner_deadline: return "planner missed its deadline";
    case DriveFault::Kind::planner_failed: return "planner failed";
    case DriveFault::Kind::kinematics_failed: return "inverse kinematics failed";
    case DriveFault::Kind::emergency_stop: return "e-stop";
  }
  return "unknown";
}

bool planner_can_stop(DriveFault::Kind kind) {
  switch (kind) {
    case DriveFault::Kind::left_operation_enabled:
    case DriveFault::Kind::tpdo_missing:
    case DriveFault::Kind::position_jump:
    case DriveFault::Kind::emergency:
    case DriveFault::Kind::drive_fault:
    case DriveFault::Kind::following_error:
    case DriveFault::Kind::heartbeat_lost:
    case DriveFault::Kind::left_operational:
      return true;
    case DriveFault::Kind::emergency_stop:  // the operator asked for every drive to stop at once
    default:
      return false;
  }
}

std::string describe(const DriveFault& f) {
  const bool machine_wide = f.kind == DriveFault::Kind::setpoints_starved || f.kind == DriveFault::Kind::planner_deadline ||
                            f.kind == DriveFault::Kind::planner_failed || f.kind == DriveFault::Kind::kinematics_failed;
  const auto where = f.node ? fmt::format("node {}", f.node) : std::string(machine_wide ? "job" : "bus");
  std::string detail;
  switch (f.kind) {
    case DriveFault::Kind::heartbeat_lost:
      detail = fmt::format("no heartbeat for {:.1f} ms", double(f.value) / 1e6);
      break;
    case DriveFault::Kind::left_operational:
      detail = fmt::format("NMT state {}", to_string(NmtState(f.value)));
      break;
    case DriveFault::Kind::emergency:
      detail = fmt::format("EMCY 0x{:04X} {} (error register 0x{:02X})", f.emcy_code, emcy_code_text(f.emcy_code),
                           f.error_register);
      break;
    case DriveFault::Kind::drive_fault:
      detail = fmt::format("statusword 0x{:04X} ({})", std::uint16_t(f.value),
                           to_string(decode_statusword(std::uint16_t(f.value))));
      break;
    case DriveFault::Kind::following_error:
      detail = fmt::format("|actual - target| = {} counts over the window", f.value);
      break;
    case DriveFault::Kind::gantry_skew:
      detail = fmt::format("{} counts from the first drive of its joint, over the window", f.value);
      break;
    case DriveFault::Kind::send_failed:
      detail = fmt::format("{} frames refused", f.value);
      break;
    case DriveFault::Kind::left_operation_enabled:
      detail = fmt::format("statusword 0x{:04X} ({}) without a fault bit: a drive-side quick stop, STO or disable",
                           std::uint16_t(f.value), to_string(decode_statusword(std::uint16_t(f.value))));
      break;
    case DriveFault::Kind::tpdo_missing:
      detail = fmt::format("no statusword/position for {} cycles (heartbeat still there)", f.value);
      break;
    case DriveFault::Kind::position_jump:
      detail = fmt::format("position actual moved {} counts in one cycle, the drive's limit allows {}", f.value,
                           f.limit);
      break;
    case DriveFault::Kind::setpoints_starved:
      detail = fmt::format("no setpoint from the planner for {} cycle(s) while moving", f.value);
      break;
    case DriveFault::Kind::planner_deadline:
      detail = fmt::format("no progress for {:.1f} ms (deadline {:.1f} ms)", double(f.value) / 1e6, double(f.limit) / 1e6);
      break;
    default: break;
  }
  return fmt::format("{}: {}{}{} in cycle {}", where, to_string(f.kind), detail.empty() ? "" : ": ", detail, f.cycle);
}

}  // namespace nurbsd::hal
