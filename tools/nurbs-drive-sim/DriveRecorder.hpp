#pragma once
// Writes every target position a simulated drive receives to a CSV file, for end-to-end checks
// of what a master sent: node, SYNC count seen so far, receive time, target position. The other
// values a master commands (a spindle's target velocity, an I/O node's outputs) go, when they
// change, to a second CSV: node, SYNC count, receive time, object, value.
#include <cstdint>
#include <cstdio>
#include <string>

namespace nurbsd::drive_sim {

class DriveRecorder {
 public:
  // Opens (truncates) the files given (an empty path: not recorded) and writes their headers;
  // throws std::runtime_error when it cannot.
  explicit DriveRecorder(const std::string& targets_path, const std::string& values_path = {});
  ~DriveRecorder();
  DriveRecorder(const DriveRecorder&) = delete;
  DriveRecorder& operator=(const DriveRecorder&) = delete;

  void record(std::uint8_t node, std::uint64_t sync_count, std::int64_t time_ns, std::int32_t target);
  // object: "target_velocity", "outputs".
  void record_value(std::uint8_t node, std::uint64_t sync_count, std::int64_t time_ns, const char* object,
                    std::int64_t value);
  void flush();

 private:
  std::FILE* file_ = nullptr;
  std::FILE* values_ = nullptr;
};

}  // namespace nurbsd::drive_sim
