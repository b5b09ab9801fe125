#include "tools/nurbs-drive-sim/DriveDictionary.hpp"

namespace nurbsd::drive_sim {

namespace {
using T = DataType;
using A = Access;

ObjectEntry& var(ObjectDictionary& od, std::uint16_t index, const char* name, DataType type, Access access,
                 std::int64_t value, bool pdo_mappable = false) {
  od.add_object(index, name, ObjectCode::var);
  return od.add_entry(index, 0, name, type, access, value, pdo_mappable);
}
}  // namespace

void add_drive_objects(ObjectDictionary& od, const DriveSettings& settings) {
  namespace o = object;
  // CiA 301. Device type: profile 402, additional information 0x0002 = servo drive.
  var(od, o::device_type, "Device type", T::unsigned32, A::ro, 0x0002'0192);
  var(od, o::error_register, "Error register", T::unsigned8, A::ro, 0, true);
  var(od, o::cob_id_sync, "COB-ID SYNC", T::unsigned32, A::rw, 0x80);
  var(od, o::communication_cycle_period, "Communication cycle period", T::unsigned32, A::rw, 0);
  od.add_object(0x1008, "Manufacturer device name", ObjectCode::var);
  od.add_text(0x1008, 0, "Manufacturer device name", A::const_, "nurbsd drive simulator");
  od.add_object(0x1009, "Manufacturer hardware version", ObjectCode::var);
  od.add_text(0x1009, 0, "Manufacturer hardware version", A::const_, "simulated");
  od.add_object(0x100A, "Manufacturer software version", ObjectCode::var);
  od.add_text(0x100A, 0, "Manufacturer software version", A::const_, "nurbs-drive-sim 0.1.0");
  od.add_object(o::cob_id_emcy, "COB-ID EMCY", ObjectCode::var);
  od.add_entry(o::cob_id_emcy, 0, "COB-ID EMCY", T::unsigned32, A::rw, 0x80, false, true);
  od.add_object(o::consumer_heartbeat_time, "Consumer heartbeat time", ObjectCode::array);
  od.add_entry(o::consumer_heartbeat_time, 0, "Highest sub-index supported", T::unsigned8, A::const_, 4);
  for (std::uint8_t sub = 1; sub <= 4; ++sub)
    od.add_entry(o::consumer_heartbeat_time, sub, "Consumer heartbeat time", T::unsigned32, A::rw, 0);
  var(od, o::producer_heartbeat_time, "Producer heartbeat time", T::unsigned16, A::rw, 0);
  od.add_object(o::identity, "Identity object", ObjectCode::record);
  od.add_entry(o::identity, 0, "Highest sub-index supported", T::unsigned8, A::const_, 4);
  od.add_entry(o::identity, 1, "Vendor-ID", T::unsigned32, A::ro, 0);  // 0: not a registered vendor
  od.add_entry(o::identity, 2, "Product code", T::unsigned32, A::ro, 0x0000'0402);
  od.add_entry(o::identity, 3, "Revision number", T::unsigned32, A::ro, 0x0001'0000);
  od.add_entry(o::identity, 4, "Serial number", T::unsigned32, A::ro, 0, false, true);  // the node-ID

  od.add_object(o::error_behaviour, "Error behavior", ObjectCode::array);
  od.add_entry(o::error_behaviour, 0, "Highest sub-index supported", T::unsigned8, A::const_, 1);
  // 0: Pre-operational (from Operational), 1: no change, 2: Stopped.
  ObjectEntry& communication_error = od.add_entry(o::error_behaviour, 1, "Communication error", T::unsigned8, A::rw, 0);
  communication_error.high_limit = 2;

  // Fault injection.
  var(od, o::fault_stop_heartbeat, "Fault injection stop heartbeat", T::boolean, A::rw, 0);
  var(od, o::fault_stop_sdo, "Fault injection stop SDO", T::boolean, A::rw, 0);
  var(od, o::fault_emcy_code, "Fault injection EMCY code", T::unsigned16, A::rw, 0);
  var(od, o::fault_following_error, "Fault injection following error", T::integer32, A::rw, 0);
  var(od, o::fault_quick_stop, "Fault injection quick stop", T::boolean, A::rw, 0);
  var(od, o::fault_stop_tpdo, "Fault injection stop TPDO", T::boolean, A::rw, 0);
  var(od, o::fault_position_jump, "Fault injection position jump", T::integer32, A::rw, 0);
  var(od, o::fault_ignore_sync, "Fault injection ignore SYNC", T::boolean, A::rw, 0);

  // CiA 402. What the drive does when it loses the master (heartbeat, SYNC, NMT stop or reset).
  ObjectEntry& abort_connection =
      var(od, o::abort_connection_option_code, "Abort connection option code", T::integer16, A::rw, 1);
  abort_connection.low_limit = 0;
  abort_connection.high_limit = 3;
  var(od, o::error_code, "Error code", T::unsigned16, A::ro, 0, true);
  var(od, o::controlword, "Controlword", T::unsigned16, A::rw, 0, true);
  var(od, o::statusword, "Statusword", T::unsigned16, A::ro, 0, true);
  var(od, o::quick_stop_option_code, "Quick stop option code", T::integer16, A::rw, 2);
  var(od, o::fault_reaction_option_code, "Fault reaction option code", T::integer16, A::rw, 2);
  var(od, o::modes_of_operation, "Modes of operation", T::integer8, A::rw, 0, true);
  var(od, o::modes_of_operation_display, "Modes of operation display", T::integer8, A::ro, 0, true);
  var(od, o::position_demand_value, "Position demand value", T::integer32, A::ro, 0, true);
  var(od, o::position_actual_value, "Position actual value", T::integer32, A::ro, 0, true);
  var(od, o::following_error_window, "Following error window", T::unsigned32, A::rw, 10'000);
  var(od, o::following_error_time_out, "Following error time out", T::unsigned16, A::rw, 0);
  var(od, o::velocity_actual_value, "Velocity actual value", T::integer32, A::ro, 0, true);
  var(od, o::target_position, "Target position", T::integer32, A::rw, 0, true);
  var(od, o::home_offset, "Home offset", T::integer32, A::rw, 0);
  var(od, o::max_profile_velocity, "Max profile velocity", T::unsigned32, A::rw, settings.max_velocity)
      .low_limit = 1;
  var(od, o::profile_acceleration, "Profile acceleration", T::unsigned32, A::rw, 5'000'000).low_limit = 1;
  var(od, o::profile_deceleration, "Profile deceleration", T::unsigned32, A::rw, 5'000'000).low_limit = 1;
  var(od, o::quick_stop_deceleration, "Quick stop deceleration", T::unsigned32, A::rw, 20'000'000).low_limit = 1;
  var(od, o::homing_method, "Homing method", T::integer8, A::rw, 0);
  od.add_object(o::homing_speeds, "Homing speeds", ObjectCode::array);
  od.add_entry(o::homing_speeds, 0, "Highest sub-index supported", T::unsigned8, A::const_, 2);
  od.add_entry(o::homing_speeds, 1, "Speed during search for switch", T::unsigned32, A::rw, 100'000);
  od.add_entry(o::homing_speeds, 2, "Speed during search for zero", T::unsigned32, A::rw, 10'000);
  var(od, o::homing_acceleration, "Homing acceleration", T::unsigned32, A::rw, 1'000'000);
  od.add_object(o::interpolation_time_period, "Interpolation time period", ObjectCode::record);
  od.add_entry(o::interpolation_time_period, 0, "Highest sub-index supported", T::unsigned8, A::const_, 2);
  od.add_entry(o::interpolation_time_period, 1, "Interpolation time period value", T::unsigned8, A::rw, 1)
      .low_limit = 1;
  ObjectEntry& exponent =
      od.add_entry(o::interpolation_time_period, 2, "Interpolation time index", T::integer8, A::rw, -3);
  exponent.low_limit = -6;  // 1 us .. 1 s
  exponent.high_limit = 0;
  var(od, o::max_acceleration, "Max acceleration", T::unsigned32, A::rw, settings.max_acceleration).low_limit = 1;
  od.add_object(o::supported_homing_methods, "Supported homing methods", ObjectCode::array);
  constexpr std::int8_t methods[] = {17, 18, 35, 37};
  od.add_entry(o::supported_homing_methods, 0, "Highest sub-index supported", T::unsigned8, A::const_, 4);
  for (std::uint8_t sub = 1; sub <= 4; ++sub)
    od.add_entry(o::supported_homing_methods, sub, "Supported homing method", T::integer8, A::const_, methods[sub - 1]);
  var(od, o::following_error_actual_value, "Following error actual value", T::integer32, A::ro, 0, true);
  var(od, o::target_velocity, "Target velocity", T::integer32, A::rw, 0, true);
  var(od, o::supported_drive_modes, "Supported drive modes", T::unsigned32, A::ro,
      kSupportsCyclicSynchronousPosition | kSupportsProfileVelocity | kSupportsHoming);
}

}  // namespace nurbsd::drive_sim
