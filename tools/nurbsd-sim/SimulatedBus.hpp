#pragma once
// nurbsd-sim's buses: `--bus sim` is one simulated CiA 402 drive per [[drives]] node
// (SimulatedDrives) on an in-process bus, standing where the machine starts; `socketcan:IFACE`
// as the shipped nurbsd opens it.
#include "tools/nurbsd/DriveBus.hpp"

namespace nurbsd::daemon {

DriveBus open_simulated_bus(const machine::MachineFile& machine, const BusSpec& bus);

}  // namespace nurbsd::daemon
