// nurbsd as shipped: the daemon frame with the motion pipeline (interpreter -> lookahead ->
// interpolator -> kinematics -> CANopen) as its job executor.
#include <spdlog/spdlog.h>

#include "tools/nurbsd/DaemonMain.hpp"
#include "tools/nurbsd/MotionJobExecutor.hpp"

namespace {

std::unique_ptr<nurbsd::daemon::JobExecutor> make_motion_executor(const nurbsd::daemon::DaemonOptions& options, std::string& error) {
  try {
    return std::make_unique<nurbsd::daemon::MotionJobExecutor>(options.machine_file, options.bus);
  } catch (const std::exception& e) {
    error = e.what();
    return nullptr;
  }
}

}  // namespace

int main(int argc, char** argv) { return nurbsd::daemon::run_daemon(argc, argv, make_motion_executor); }
