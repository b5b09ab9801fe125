#include "ProgressBar.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <string>

namespace nurbsd::plan {

ProgressBar::ProgressBar(std::uintmax_t total) : total_(std::max<std::uintmax_t>(total, 1)), enabled_(isatty(2) != 0) {}

void ProgressBar::update(std::uintmax_t done, double seconds_planned) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  constexpr int width = 40;
  const double f = std::min(1.0, static_cast<double>(done) / static_cast<double>(total_));
  const int filled = static_cast<int>(f * width);
  std::fprintf(stderr, "\r[%s%s] %3d%%  %.1f s of motion planned", std::string(filled, '#').c_str(),
               std::string(width - filled, ' ').c_str(), static_cast<int>(f * 100.0), seconds_planned);
  std::fflush(stderr);
}

void ProgressBar::finish() {
  if (!enabled_ || last_ == std::chrono::steady_clock::time_point{}) return;
  std::fprintf(stderr, "\r%*s\r", 80, "");
  std::fflush(stderr);
}

}  // namespace nurbsd::plan
