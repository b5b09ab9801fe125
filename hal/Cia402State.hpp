#pragma once
// The CiA 402 (IEC 61800-7-201) power drive state machine as the statusword shows it, and the
// controlword commands that move it: the master's reading of the standard. The drive simulator
// (tools/nurbs-drive-sim/Cia402StateMachine) has its own, written apart on purpose: it is the
// independent peer the master is tested against, so a wrong bit or state here is not copied there.
#include <cstdint>

namespace nurbsd::hal {

enum class Cia402State {
  not_ready_to_switch_on,
  switch_on_disabled,
  ready_to_switch_on,
  switched_on,
  operation_enabled,
  quick_stop_active,
  fault_reaction_active,
  fault,
  unknown,  // a bit pattern the profile does not define
};

// Statusword bits 0-3, 5, 6 as CiA 402 table "State coding" defines them (masks 0x4F and 0x6F).
Cia402State decode_statusword(std::uint16_t statusword);
const char* to_string(Cia402State state);

namespace statusword_bit {
inline constexpr std::uint16_t voltage_enabled = 1 << 4;
inline constexpr std::uint16_t warning = 1 << 7;
inline constexpr std::uint16_t remote = 1 << 9;
inline constexpr std::uint16_t target_reached = 1 << 10;
inline constexpr std::uint16_t internal_limit_active = 1 << 11;
inline constexpr std::uint16_t following_error = 1 << 13;  // CSP: drive-side following error
}  // namespace statusword_bit

// Controlword values of the device control commands (CiA 402 table "Command coding").
namespace controlword {
inline constexpr std::uint16_t shutdown = 0x0006;
inline constexpr std::uint16_t switch_on = 0x0007;
inline constexpr std::uint16_t disable_operation = 0x0007;
inline constexpr std::uint16_t enable_operation = 0x000F;
inline constexpr std::uint16_t disable_voltage = 0x0000;
inline constexpr std::uint16_t quick_stop = 0x0002;
inline constexpr std::uint16_t fault_reset = 0x0080;  // acts on the rising edge of bit 7
}  // namespace controlword

}  // namespace nurbsd::hal
