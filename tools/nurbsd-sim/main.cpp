// nurbsd-sim: nurbsd as shipped, plus `--bus sim` (simulated CiA 402 drives on an in-process bus),
// for trials and tests without a CAN interface. Same command line, DDS interface and pipeline.
#include "tools/nurbsd-sim/SimulatedBus.hpp"
#include "tools/nurbsd/DaemonMain.hpp"
#include "tools/nurbsd/MotionJobExecutor.hpp"

int main(int argc, char** argv) {
  using namespace nurbsd::daemon;
  return run_daemon(argc, argv, motion_executor_factory(open_simulated_bus));
}
