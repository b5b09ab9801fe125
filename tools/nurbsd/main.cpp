// nurbsd as shipped: the daemon frame with the motion pipeline (interpreter -> lookahead ->
// interpolator -> kinematics -> CANopen) as its job executor, on SocketCAN. It links no drive
// simulator: `--bus sim` is nurbsd-sim's (tools/nurbsd-sim).
#include "tools/nurbsd/DaemonMain.hpp"
#include "tools/nurbsd/MotionJobExecutor.hpp"

int main(int argc, char** argv) {
  using namespace nurbsd::daemon;
  return run_daemon(argc, argv, motion_executor_factory(open_socketcan_bus));
}
