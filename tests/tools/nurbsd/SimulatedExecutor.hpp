#pragma once
// A MotionJobExecutor on simulated drives, as nurbsd-sim --bus sim runs it, keeping hold of the
// drives so that a test can attach an independent node to their bus.
#include <memory>

#include "tools/nurbsd-sim/SimulatedDrives.hpp"
#include "tools/nurbsd/MotionJobExecutor.hpp"

namespace nurbsd::daemon::test {

inline MotionJobExecutor* simulated_executor(const char* machine_file, std::shared_ptr<SimulatedDrives>& drives) {
  const auto machine = std::make_shared<const machine::MachineFile>(machine::load_machine_file(machine_file));
  const auto open = [&drives](const machine::MachineFile& m, const BusSpec&) {
    drives = std::make_shared<SimulatedDrives>(*m.bus, power_on_joints(m));
    return DriveBus{drives->master_end(), drives};
  };
  return new MotionJobExecutor(machine, BusSpec::parse("sim"), open);
}

}  // namespace nurbsd::daemon::test
