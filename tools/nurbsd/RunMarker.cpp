#include "tools/nurbsd/RunMarker.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <system_error>

#include <fmt/chrono.h>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

namespace nurbsd::daemon {

std::filesystem::path RunMarker::default_directory() {
  if (const char* dir = std::getenv("NURBSD_STATE_DIR"); dir && *dir) return dir;
  if (const char* dirs = std::getenv("STATE_DIRECTORY"); dirs && *dirs) {
    const std::string all(dirs);
    return all.substr(0, all.find(':'));
  }
  return {};
}

RunMarker::RunMarker(const std::filesystem::path& directory, const std::string& machine) {
  if (directory.empty()) {
    spdlog::info("no state directory (NURBSD_STATE_DIR, or systemd's StateDirectory): a restart after a crash "
                 "will not be recognised");
    return;
  }
  path_ = directory / (machine + ".running");
  std::error_code ec;
  if (std::filesystem::exists(path_, ec)) {
    std::ifstream in(path_);
    std::getline(in, crashed_run_);
    if (crashed_run_.empty()) crashed_run_ = "a run that left no details";
  }
  std::ofstream out(path_, std::ios::trunc);
  out << fmt::format("pid {} since {:%Y-%m-%d %H:%M:%S} UTC\n", ::getpid(),
                     fmt::gmtime(std::chrono::system_clock::to_time_t(std::chrono::system_clock::now())));
  written_ = bool(out);
  if (!written_)
    spdlog::warn("cannot write the run marker {}: a restart after a crash will not be recognised (set NURBSD_STATE_DIR)",
                 path_.string());
}

RunMarker::~RunMarker() {
  std::error_code ec;
  if (written_) std::filesystem::remove(path_, ec);
}

}  // namespace nurbsd::daemon
