#pragma once
// How nurbsctl shows a machine's status: the full record, or one progress line.
#include <string>

#include "hal/dds/DdsSamples.hpp"

namespace nurbsd::ctl {

std::string status_report(const hal::StatusSample& status);
// "[##########----------]  50.0%  line 12  100.0 mm/s  x1.00  running"
std::string progress_line(const hal::StatusSample& status, int bar_width = 30);

}  // namespace nurbsd::ctl
