#pragma once
// SDO abort codes of CiA 301 (table "SDO abort codes") that the simulated drive answers with.
#include <cstdint>

namespace nurbsd::drive_sim {

enum class SdoAbort : std::uint32_t {
  none = 0,
  toggle_bit_not_alternated = 0x0503'0000,
  protocol_timed_out = 0x0504'0000,
  command_specifier_invalid = 0x0504'0001,
  out_of_memory = 0x0504'0005,
  unsupported_access = 0x0601'0000,
  read_of_write_only = 0x0601'0001,
  write_of_read_only = 0x0601'0002,
  object_does_not_exist = 0x0602'0000,
  object_not_mappable = 0x0604'0041,
  pdo_length_exceeded = 0x0604'0042,
  parameter_incompatibility = 0x0604'0043,
  length_mismatch = 0x0607'0010,
  length_too_high = 0x0607'0012,
  length_too_low = 0x0607'0013,
  subindex_does_not_exist = 0x0609'0011,
  invalid_value = 0x0609'0030,
  value_too_high = 0x0609'0031,
  value_too_low = 0x0609'0032,
  general_error = 0x0800'0000,
  device_state = 0x0800'0022,
};

}  // namespace nurbsd::drive_sim
