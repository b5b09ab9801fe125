#include "tools/nurbs-drive-sim/DriveRecorder.hpp"

#include <cerrno>
#include <cinttypes>
#include <cstring>
#include <stdexcept>

#include <fmt/format.h>

namespace nurbsd::drive_sim {

DriveRecorder::DriveRecorder(const std::string& path) : file_(std::fopen(path.c_str(), "w")) {
  if (!file_) throw std::runtime_error(fmt::format("cannot write {}: {}", path, std::strerror(errno)));
  // A large buffer: one row per drive per cycle must not cost a write(2) each.
  std::setvbuf(file_, nullptr, _IOFBF, 1 << 16);
  std::fputs("node,sync_count,time_ns,target_position,statusword,position_actual,event,detail\n", file_);
}

DriveRecorder::~DriveRecorder() { std::fclose(file_); }

void DriveRecorder::record(const DriveSample& s, std::string_view event, std::string_view detail) {
  std::fprintf(file_, "%u,%" PRIu64 ",%" PRId64 ",%" PRId32 ",0x%04X,%" PRId32 ",%.*s,%.*s\n", unsigned(s.node),
               s.sync_count, s.time_ns, s.target, unsigned(s.statusword), s.position_actual, int(event.size()),
               event.data(), int(detail.size()), detail.data());
  // Events are rare and are what a test asks about after a kill: they reach the file at once.
  if (event != "target") std::fflush(file_);
}

void DriveRecorder::flush() { std::fflush(file_); }

}  // namespace nurbsd::drive_sim
