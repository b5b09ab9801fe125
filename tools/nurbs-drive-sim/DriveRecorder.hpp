#pragma once
// Writes what simulated drives receive and do to a CSV file, for end-to-end checks of a master: every
// target position received (event `target`), and the drive's own events - CiA 402 state changes,
// heartbeat and SYNC loss, EMCY, NMT changes, and the motion it makes on its own clock when no SYNC
// comes (event `motion`) - each with the statusword and position actual at that moment.
//
//   node,sync_count,time_ns,target_position,statusword,position_actual,event,detail
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace nurbsd::drive_sim {

struct DriveSample {
  std::uint8_t node = 0;
  std::uint64_t sync_count = 0;  // SYNC frames seen so far
  std::int64_t time_ns = 0;      // CLOCK_MONOTONIC
  std::int32_t target = 0;       // the target received (`target`), else the last one
  std::uint16_t statusword = 0;
  std::int32_t position_actual = 0;
};

class DriveRecorder {
 public:
  // Opens (truncates) path and writes the header; throws std::runtime_error when it cannot.
  explicit DriveRecorder(const std::string& path);
  ~DriveRecorder();
  DriveRecorder(const DriveRecorder&) = delete;
  DriveRecorder& operator=(const DriveRecorder&) = delete;

  // event: "target", "state", "heartbeat", "heartbeat_lost", "sync_lost", "emcy", "nmt", "motion", ...;
  // detail: free text without commas (a state name, an EMCY code).
  void record(const DriveSample& sample, std::string_view event = "target", std::string_view detail = {});
  void flush();

 private:
  std::FILE* file_;
};

}  // namespace nurbsd::drive_sim
