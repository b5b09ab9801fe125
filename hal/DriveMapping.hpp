#pragma once
// One [[drives]] entry of a machine file: which joint a CiA 402 drive moves and how joint units
// (mm or deg) become drive counts. Two drives may move one joint (dual-motor gantry).
#include <cstdint>
#include <optional>
#include <string>

namespace nurbsd::hal {

struct DriveMapping {
  std::uint8_t node = 0;
  std::string joint;
  std::size_t joint_index = 0;  // position of `joint` in the machine's [[joints]]
  double counts_per_unit = 1.0;  // > 0
  int sign = 1;                  // +1 or -1: motor direction against the joint's
  std::int32_t offset_counts = 0;  // counts at joint value 0
  // The drive's velocity limit 0x607F (counts/s) as read at bring-up; 0 = unknown. Bounds how far a
  // position actual can plausibly move in one cycle.
  std::uint32_t max_velocity_counts_s = 0;

  // counts = sign * value * counts_per_unit + offset, rounded; nullopt beyond INTEGER32.
  std::optional<std::int32_t> to_counts(double value) const;
  double to_joint(std::int32_t counts) const;
};

}  // namespace nurbsd::hal
