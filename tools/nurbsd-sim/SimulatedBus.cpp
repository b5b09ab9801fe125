#include "tools/nurbsd-sim/SimulatedBus.hpp"

#include <stdexcept>

#include "tools/nurbsd-sim/SimulatedDrives.hpp"

namespace nurbsd::daemon {

DriveBus open_simulated_bus(const machine::MachineFile& machine, const BusSpec& bus) {
  if (bus.kind != BusSpec::Kind::sim) return open_socketcan_bus(machine, bus);
  if (!machine.bus) throw std::runtime_error(machine.path.string() + ": simulated drives need [bus] and [[drives]]");
  auto drives = std::make_shared<SimulatedDrives>(*machine.bus, power_on_joints(machine));
  return {drives->master_end(), drives};
}

}  // namespace nurbsd::daemon
