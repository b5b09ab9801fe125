#include "tools/nurbs-drive-sim/DriveRecorder.hpp"

#include <cerrno>
#include <cinttypes>
#include <cstring>
#include <stdexcept>

#include <fmt/format.h>

namespace nurbsd::drive_sim {

namespace {

std::FILE* open_csv(const std::string& path, const char* header) {
  if (path.empty()) return nullptr;
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error(fmt::format("cannot write {}: {}", path, std::strerror(errno)));
  // A large buffer: one row per drive per cycle must not cost a write(2) each.
  std::setvbuf(f, nullptr, _IOFBF, 1 << 16);
  std::fputs(header, f);
  return f;
}

}  // namespace

DriveRecorder::DriveRecorder(const std::string& targets_path, const std::string& values_path)
    : file_(open_csv(targets_path, "node,sync_count,time_ns,target_position\n")) {
  try {
    values_ = open_csv(values_path, "node,sync_count,time_ns,object,value\n");
  } catch (...) {
    if (file_) std::fclose(file_);
    throw;
  }
}

DriveRecorder::~DriveRecorder() {
  if (file_) std::fclose(file_);
  if (values_) std::fclose(values_);
}

void DriveRecorder::record(std::uint8_t node, std::uint64_t sync_count, std::int64_t time_ns, std::int32_t target) {
  if (file_) std::fprintf(file_, "%u,%" PRIu64 ",%" PRId64 ",%" PRId32 "\n", unsigned(node), sync_count, time_ns, target);
}

void DriveRecorder::record_value(std::uint8_t node, std::uint64_t sync_count, std::int64_t time_ns, const char* object,
                                 std::int64_t value) {
  if (values_)
    std::fprintf(values_, "%u,%" PRIu64 ",%" PRId64 ",%s,%" PRId64 "\n", unsigned(node), sync_count, time_ns, object,
                 value);
}

void DriveRecorder::flush() {
  if (file_) std::fflush(file_);
  if (values_) std::fflush(values_);
}

}  // namespace nurbsd::drive_sim
