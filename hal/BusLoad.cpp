#include "hal/BusLoad.hpp"

#include <fmt/format.h>

#include <array>

namespace nurbsd::hal {

namespace {
// The CiA 301 bit timing table.
constexpr std::array<std::uint32_t, 8> standard_bitrates{10'000,  20'000,  50'000,  125'000,
                                                         250'000, 500'000, 800'000, 1'000'000};
constexpr int csp_pdo_bytes = 6;  // controlword/statusword (2) + position (4)
}  // namespace

int can_frame_bits(int data_bytes) {
  // SOF, 11-bit id, RTR, IDE, r0, DLC, data, CRC: the 34 + 8n bits that stuffing applies to; then
  // CRC delimiter, ACK slot and delimiter, EOF (7) and interframe space (3): 13 bits unstuffed.
  const int stuffed = 34 + 8 * data_bytes;
  return stuffed + 13 + (stuffed - 1) / 4;
}

BusLoad compute_bus_load(const BusLoadInput& in) {
  BusLoad out;
  out.bits_per_cycle = can_frame_bits(0) + 2.0 * in.drives * can_frame_bits(csp_pdo_bytes) + in.auxiliary_bits_per_cycle;
  const double heartbeat_bits_per_second =
      (in.drives + in.auxiliary_nodes) * can_frame_bits(1) * (1000.0 / in.heartbeat_ms);
  out.bits_per_second = out.bits_per_cycle * in.cycle_hz + heartbeat_bits_per_second;
  out.load = out.bits_per_second / in.bitrate;
  out.verdict = out.load > bus_load_refuse ? BusLoad::Verdict::refuse
                : out.load > bus_load_warn ? BusLoad::Verdict::warn
                                           : BusLoad::Verdict::ok;
  out.max_cycle_hz = (bus_load_warn * in.bitrate - heartbeat_bits_per_second) / out.bits_per_cycle;
  if (out.max_cycle_hz < 0) out.max_cycle_hz = 0;
  for (auto rate : standard_bitrates) {
    if (out.bits_per_second <= bus_load_warn * rate) {
      out.fitting_bitrate = rate;
      break;
    }
  }
  return out;
}

std::string describe(const BusLoad& load, const BusLoadInput& in) {
  auto text = fmt::format("CAN bus load {:.1f} % at {:g} Hz, {} kbit/s ({} drive{}, worst-case bit stuffing)",
                          100 * load.load, in.cycle_hz, in.bitrate / 1000, in.drives, in.drives == 1 ? "" : "s");
  if (load.verdict == BusLoad::Verdict::ok) return text;
  text += fmt::format("; within {:.0f} %: cycle hz <= {:.0f}", 100 * bus_load_warn, load.max_cycle_hz);
  if (load.fitting_bitrate > in.bitrate)
    text += fmt::format(" or bitrate {} kbit/s", load.fitting_bitrate / 1000);
  else if (load.fitting_bitrate == 0)
    text += ", or split the drives over more than one bus (no CAN bitrate carries it)";
  return text;
}

}  // namespace nurbsd::hal
