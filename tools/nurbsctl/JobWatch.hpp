#pragma once
// Follows one job through a machine's status stream, as `nurbsctl run` sees it: status from
// before the job ran (the previous job's end, "loaded") is not about it; the first done,
// aborted or fault after it ran is its end, even when running and the end arrive together.
#include <optional>
#include <vector>

#include "hal/dds/DdsSamples.hpp"

namespace nurbsd::ctl {

class JobWatch {
 public:
  // Feeds status in arrival order; returns the status that ended the job, once it has ended.
  std::optional<hal::StatusSample> feed(const std::vector<hal::StatusSample>& batch);
  bool started() const { return started_; }

 private:
  bool started_ = false;
};

}  // namespace nurbsd::ctl
