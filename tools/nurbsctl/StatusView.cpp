#include "tools/nurbsctl/StatusView.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace nurbsd::ctl {

std::string status_report(const hal::StatusSample& s) {
  std::string out = fmt::format(
      "machine        {}\n"
      "state          {}\n"
      "program        {}\n"
      "line           {}\n"
      "progress       {:.1f} %\n"
      "position       X {:.3f}  Y {:.3f}  Z {:.3f} mm\n"
      "joints         {:.3f}\n"
      "feed           {:.1f} mm/s (override x{:.2f})\n"
      "cycles         {} ({} overruns, longest {:.1f} us)\n",
      s.machine, s.state, s.program.empty() ? "-" : s.program, s.line, 100.0 * s.progress, s.position[0],
      s.position[1], s.position[2], fmt::join(s.joints, " "), s.feed_mm_s, s.feed_override, s.cycles, s.overruns,
      s.max_cycle_us);
  if (!s.homed.empty() || !s.not_homed.empty())
    out += fmt::format("homed          {}{}\n", s.homed.empty() ? "-" : s.homed,
                       s.not_homed.empty() ? "" : "  (not homed: " + s.not_homed + ")");
  if (!s.error.empty()) out += fmt::format("error          {}\n", s.error);
  return out;
}

std::string progress_line(const hal::StatusSample& s, int bar_width) {
  const double fraction = std::clamp(s.progress, 0.0, 1.0);
  const int filled = static_cast<int>(std::lround(fraction * bar_width));
  return fmt::format("[{}{}] {:5.1f}%  line {}  {:.1f} mm/s  x{:.2f}  {}", std::string(filled, '#'),
                     std::string(bar_width - filled, '-'), 100.0 * fraction, s.line, s.feed_mm_s, s.feed_override,
                     s.state);
}

}  // namespace nurbsd::ctl
