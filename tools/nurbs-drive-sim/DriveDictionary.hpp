#pragma once
// The object dictionary of the simulated CiA 402 servo drive (CiA 301 communication objects,
// the CiA 402 objects a cyclic-synchronous-position master uses and those of profile velocity mode,
// for a spindle, and the manufacturer fault
// injection objects), less the PDO objects, which PdoMapping declares.
// machines/nurbsd-drive.eds describes exactly this dictionary.
#include <cstdint>

#include "tools/nurbs-drive-sim/DriveSettings.hpp"
#include "tools/nurbs-drive-sim/ObjectDictionary.hpp"

namespace nurbsd::drive_sim {

namespace object {
constexpr std::uint16_t device_type = 0x1000;
constexpr std::uint16_t error_register = 0x1001;
constexpr std::uint16_t cob_id_sync = 0x1005;
constexpr std::uint16_t communication_cycle_period = 0x1006;
constexpr std::uint16_t cob_id_emcy = 0x1014;
constexpr std::uint16_t consumer_heartbeat_time = 0x1016;
constexpr std::uint16_t producer_heartbeat_time = 0x1017;
constexpr std::uint16_t identity = 0x1018;
constexpr std::uint16_t error_behaviour = 0x1029;  // sub 1: communication error
// Manufacturer objects: fault injection for tests.
constexpr std::uint16_t fault_stop_heartbeat = 0x2000;
constexpr std::uint16_t fault_stop_sdo = 0x2001;
constexpr std::uint16_t fault_emcy_code = 0x2002;
constexpr std::uint16_t fault_following_error = 0x2003;
constexpr std::uint16_t fault_quick_stop = 0x2004;     // the drive quick-stops by itself (its own input, STO)
constexpr std::uint16_t fault_stop_tpdo = 0x2005;      // TPDOs stop, the heartbeat goes on
constexpr std::uint16_t fault_position_jump = 0x2006;  // counts added to the position actual it reports (not to its loop's)
constexpr std::uint16_t fault_ignore_sync = 0x2007;    // SYNC is not acted on: no motion step, no TPDO
// CiA 402.
constexpr std::uint16_t abort_connection_option_code = 0x6007;
constexpr std::uint16_t error_code = 0x603F;
constexpr std::uint16_t controlword = 0x6040;
constexpr std::uint16_t statusword = 0x6041;
constexpr std::uint16_t quick_stop_option_code = 0x605A;
constexpr std::uint16_t fault_reaction_option_code = 0x605E;
constexpr std::uint16_t modes_of_operation = 0x6060;
constexpr std::uint16_t modes_of_operation_display = 0x6061;
constexpr std::uint16_t position_demand_value = 0x6062;
constexpr std::uint16_t position_actual_value = 0x6064;
constexpr std::uint16_t following_error_window = 0x6065;
constexpr std::uint16_t following_error_time_out = 0x6066;
constexpr std::uint16_t velocity_actual_value = 0x606C;
constexpr std::uint16_t target_position = 0x607A;
constexpr std::uint16_t home_offset = 0x607C;
constexpr std::uint16_t max_profile_velocity = 0x607F;
constexpr std::uint16_t profile_acceleration = 0x6083;
constexpr std::uint16_t profile_deceleration = 0x6084;
constexpr std::uint16_t quick_stop_deceleration = 0x6085;
constexpr std::uint16_t homing_method = 0x6098;
constexpr std::uint16_t homing_speeds = 0x6099;        // 1: search for switch, 2: search for zero
constexpr std::uint16_t homing_acceleration = 0x609A;
constexpr std::uint16_t interpolation_time_period = 0x60C2;
constexpr std::uint16_t max_acceleration = 0x60C5;
constexpr std::uint16_t supported_homing_methods = 0x60E3;
constexpr std::uint16_t following_error_actual_value = 0x60F4;
constexpr std::uint16_t target_velocity = 0x60FF;
constexpr std::uint16_t supported_drive_modes = 0x6502;
}  // namespace object

// Modes of operation 8 and 3 (a spindle), and their bits in 0x6502.
constexpr std::int8_t kCyclicSynchronousPosition = 8;
constexpr std::int8_t kProfileVelocity = 3;
constexpr std::uint32_t kSupportsCyclicSynchronousPosition = 1u << 7;
constexpr std::uint32_t kSupportsProfileVelocity = 1u << 2;
// Homing mode 6, and its bit in 0x6502.
constexpr std::int8_t kHomingMode = 6;
constexpr std::uint32_t kSupportsHoming = 1u << 5;

// 0x6007 values (CiA 402-2).
enum class AbortConnection : std::int16_t { no_action = 0, fault_signal = 1, disable_voltage = 2, quick_stop = 3 };

void add_drive_objects(ObjectDictionary& dictionary, const DriveSettings& settings);

}  // namespace nurbsd::drive_sim
