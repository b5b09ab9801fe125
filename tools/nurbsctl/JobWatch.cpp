#include "tools/nurbsctl/JobWatch.hpp"

namespace nurbsd::ctl {

std::optional<hal::StatusSample> JobWatch::feed(const std::vector<hal::StatusSample>& batch) {
  for (const hal::StatusSample& s : batch) {
    if (s.state == "running" || s.state == "paused") started_ = true;
    if (started_ && (s.state == "done" || s.state == "aborted" || s.state == "fault")) return s;
  }
  return std::nullopt;
}

}  // namespace nurbsd::ctl
