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
  if (!s.stop.empty()) out += fmt::format("stop           {}\n", s.stop);
  out += fmt::format("spindle        {} {:.0f} rpm commanded, {:.0f} rpm actual{} (override {:.0f} %)\n",
                     s.spindle_direction, s.spindle_commanded_rpm, s.spindle_actual_rpm,
                     s.spindle_at_speed ? ", at speed" : "", 100.0 * s.spindle_override);
  out += fmt::format("coolant        {}\n", s.mist && s.flood ? "mist and flood" : s.mist ? "mist" : s.flood ? "flood" : "off");
  out += fmt::format("outputs        0x{:02X} (M62-M65: bit n is P n)\n", s.outputs);
  out += fmt::format("optional stop  {}\n", s.optional_stop ? "on (M1 stops)" : "off (M1 goes on)");
  out += fmt::format("tool           {}\n", s.tool);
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
