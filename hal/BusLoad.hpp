#pragma once
// CAN bus load of the cyclic CANopen traffic, with worst-case bit stuffing: a configuration the bus
// cannot carry is refused before any drive moves.
#include <cstdint>
#include <string>

namespace nurbsd::hal {

// Bits on the wire of a classic base-format (11-bit) data frame with `data_bytes` bytes, worst-case
// stuffing, interframe space included: 8n + 47 + floor((34 + 8n - 1) / 4).
int can_frame_bits(int data_bytes);

struct BusLoadInput {
  std::uint32_t bitrate = 1'000'000;
  double cycle_hz = 1000;
  int drives = 1;
  std::uint16_t heartbeat_ms = 100;
  // Nodes beside the drives (spindle, I/O) with a heartbeat each, and their PDO bits per cycle on average.
  int auxiliary_nodes = 0;
  double auxiliary_bits_per_cycle = 0.0;
};

struct BusLoad {
  enum class Verdict { ok, warn, refuse };
  double bits_per_cycle = 0;     // SYNC + one RPDO1 and one TPDO1 per drive
  double bits_per_second = 0;    // cyclic traffic plus heartbeats
  double load = 0;               // fraction of the bitrate
  Verdict verdict = Verdict::ok;
  double max_cycle_hz = 0;             // highest cycle rate that stays within 70 % at this bitrate
  std::uint32_t fitting_bitrate = 0;   // lowest standard bitrate within 70 % at this cycle rate, 0 if none
};

inline constexpr double bus_load_warn = 0.70;
inline constexpr double bus_load_refuse = 1.00;

BusLoad compute_bus_load(const BusLoadInput& input);
// "bus load 143.5 % at 1000 Hz, 1000 kbit/s (6 drives): ...; fits: 487 Hz or ..." for logs and errors.
std::string describe(const BusLoad& load, const BusLoadInput& input);

}  // namespace nurbsd::hal
