#include "tools/nurbs-drive-sim/ScheduledFault.hpp"

#include <charconv>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace nurbsd::drive_sim {

namespace {
std::int64_t parse_number(std::string_view text, std::string_view whole, const char* what) {
  int base = 10;
  bool negative = false;
  if (!text.empty() && text.front() == '-') {
    negative = true;
    text.remove_prefix(1);
  }
  if (text.starts_with("0x") || text.starts_with("0X")) {
    base = 16;
    text.remove_prefix(2);
  }
  std::int64_t value = 0;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value, base);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size())
    throw std::invalid_argument(fmt::format("'{}': {} is not a number", whole, what));
  return negative ? -value : value;
}
}  // namespace

const char* to_string(FaultKind kind) {
  switch (kind) {
    case FaultKind::stop_heartbeat: return "stop heartbeat";
    case FaultKind::stop_sdo: return "stop SDO";
    case FaultKind::emcy_fault: return "fault";
    case FaultKind::following_error: return "following error";
    case FaultKind::quick_stop: return "quick stop";
    case FaultKind::stop_tpdo: return "stop TPDO";
    case FaultKind::position_jump: return "position jump";
    case FaultKind::ignore_sync: return "ignore SYNC";
  }
  return "?";
}

ScheduledFault parse_scheduled_fault(FaultKind kind, std::string_view text) {
  ScheduledFault fault;
  fault.kind = kind;
  std::string_view rest = text;
  if (auto at = rest.find('@'); at != std::string_view::npos) {
    const std::int64_t sync = parse_number(rest.substr(at + 1), text, "the SYNC count after '@'");
    if (sync < 0) throw std::invalid_argument(fmt::format("'{}': the SYNC count must not be negative", text));
    fault.at_sync = std::uint64_t(sync);
    rest = rest.substr(0, at);
  }
  const bool needs_value =
      kind == FaultKind::emcy_fault || kind == FaultKind::following_error || kind == FaultKind::position_jump;
  const auto colon = rest.find(':');
  if (needs_value && colon == std::string_view::npos)
    throw std::invalid_argument(fmt::format("'{}': expected NODE:VALUE[@SYNC]", text));
  if (!needs_value && colon != std::string_view::npos)
    throw std::invalid_argument(fmt::format("'{}': expected NODE[@SYNC]", text));
  const std::int64_t node = parse_number(rest.substr(0, colon), text, "the node-ID");
  if (node < 1 || node > 127) throw std::invalid_argument(fmt::format("'{}': node-ID must be 1..127", text));
  fault.node = std::uint8_t(node);
  if (needs_value) {
    fault.value = parse_number(rest.substr(colon + 1), text, "the value");
    if (kind == FaultKind::emcy_fault && (fault.value <= 0 || fault.value > 0xFFFF))
      throw std::invalid_argument(fmt::format("'{}': an EMCY error code is 0x0001..0xFFFF", text));
  }
  return fault;
}

}  // namespace nurbsd::drive_sim
