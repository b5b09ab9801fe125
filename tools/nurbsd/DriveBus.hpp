#pragma once
// The bus of `--bus` as the executor's CANopen master gets it. The shipped nurbsd opens SocketCAN
// only; nurbsd-sim (tools/nurbsd-sim) adds `--bus sim`, simulated drives on an in-process bus, so
// that the production daemon carries no drive simulator.
#include <functional>
#include <memory>
#include <vector>

#include "hal/CanBus.hpp"
#include "tools/machine-file/MachineFile.hpp"
#include "tools/nurbsd/BusSpec.hpp"

namespace nurbsd::daemon {

struct DriveBus {
  std::shared_ptr<hal::CanBus> bus;
  // What serves the far end in-process (nurbsd-sim's drives), if anything: kept while the master runs.
  std::shared_ptr<void> drives;
};

// Throws std::runtime_error saying why the bus cannot be opened.
using DriveBusOpener = std::function<DriveBus(const machine::MachineFile&, const BusSpec&)>;

// `socketcan:IFACE`; `sim` is refused with where to find it (nurbsd-sim).
DriveBus open_socketcan_bus(const machine::MachineFile& machine, const BusSpec& bus);

// The joints (mm or deg, [[joints]] order) of the machine standing at its program start: where
// drives stand at power-on when nothing else says so (simulated drives). Throws std::runtime_error
// when the robot cannot reach it.
std::vector<double> power_on_joints(const machine::MachineFile& machine);

}  // namespace nurbsd::daemon
