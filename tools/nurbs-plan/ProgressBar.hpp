#pragma once
// A one-line progress bar on stderr, drawn only when stderr is a terminal and at most ten times
// a second, so that piping nurbs-plan or running it in CI prints nothing of it.

#include <chrono>
#include <cstdint>

namespace nurbsd::plan {

class ProgressBar {
 public:
  explicit ProgressBar(std::uintmax_t total);
  // done: how much of total is through (bytes of the program read).
  void update(std::uintmax_t done, double seconds_planned);
  void finish();

 private:
  std::uintmax_t total_;
  bool enabled_;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace nurbsd::plan
