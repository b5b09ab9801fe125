#pragma once
// Tells a restart after a crash from a clean start: a file "<dir>/<machine>.running" holds the pid and
// start time while nurbsd runs and is removed when it stops in order. Found at start-up, it means the
// last nurbsd died (kill -9, a crash, OOM, power): the new one says so in its log and status and leaves
// the drives disabled until told. dir: $NURBSD_STATE_DIR, else the first of systemd's $STATE_DIRECTORY
// (the unit's StateDirectory=nurbsd); with neither there is no marker (logged).
#include <filesystem>
#include <string>

namespace nurbsd::daemon {

class RunMarker {
 public:
  // Writes the marker; a directory that cannot be written is logged, not fatal (no marker then).
  RunMarker(const std::filesystem::path& directory, const std::string& machine);
  ~RunMarker();  // the orderly stop: removes the marker
  RunMarker(const RunMarker&) = delete;
  RunMarker& operator=(const RunMarker&) = delete;

  // Empty when neither variable is set.
  static std::filesystem::path default_directory();
  // Empty after a clean stop; else what the marker of the run that died said ("pid 1234 since ...").
  const std::string& crashed_run() const { return crashed_run_; }

 private:
  std::filesystem::path path_;
  std::string crashed_run_;
  bool written_ = false;
};

}  // namespace nurbsd::daemon
