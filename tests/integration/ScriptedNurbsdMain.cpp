// nurbsd-scripted: the nurbsd frame (same command line, DDS, state machine) with the
// ScriptedJobExecutor stand-in instead of the motion pipeline. For tests only; not installed.
// NURBSD_SCRIPTED_LINE_MS sets the time per program line (default 100).
#include <cstdlib>
#include <memory>

#include "tests/integration/ScriptedJobExecutor.hpp"
#include "tools/nurbsd/DaemonMain.hpp"

int main(int argc, char** argv) {
  return nurbsd::daemon::run_daemon(argc, argv, [](const nurbsd::daemon::DaemonOptions&, std::string&) {
    const char* per_line = std::getenv("NURBSD_SCRIPTED_LINE_MS");
    const long ms = per_line ? std::strtol(per_line, nullptr, 10) : 100;
    return std::make_unique<nurbsd::daemon::test::ScriptedJobExecutor>(std::chrono::milliseconds(ms > 0 ? ms : 100));
  });
}
