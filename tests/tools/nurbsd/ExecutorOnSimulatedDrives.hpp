#pragma once
// Test bench: a MotionJobExecutor on nurbsd-sim's simulated drives (`--bus sim`), keeping hold of
// the drives so that a test can attach an independent peer to their bus, and polling it until a
// condition holds.
#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <thread>

#include "tools/nurbsd-sim/SimulatedDrives.hpp"
#include "tools/nurbsd/MotionJobExecutor.hpp"

namespace nurbsd::daemon::test {

// edit: changes to the machine file as read (a test's own bus timing), before the drives come up.
inline std::unique_ptr<MotionJobExecutor> executor_on_simulated_drives(
    const std::string& machine_file, std::shared_ptr<SimulatedDrives>& drives,
    const std::function<void(machine::MachineFile&)>& edit = {}) {
  auto file = std::make_shared<machine::MachineFile>(machine::load_machine_file(machine_file));
  if (edit) edit(*file);
  const std::shared_ptr<const machine::MachineFile> machine = file;
  const auto open = [&drives](const machine::MachineFile& m, const BusSpec&) {
    drives = std::make_shared<SimulatedDrives>(*m.bus, power_on_joints(m));
    return DriveBus{drives->master_end(), drives};
  };
  return std::make_unique<MotionJobExecutor>(machine, BusSpec::parse("sim"), open);
}

inline ExecutorSnapshot poll(JobExecutor& executor) {
  ExecutorSnapshot s;
  executor.poll(s);
  return s;
}

// Polls until `done` holds or timeout; the last snapshot.
template <typename F>
ExecutorSnapshot poll_until(JobExecutor& executor, F done, std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  ExecutorSnapshot s;
  do {
    executor.poll(s);
    if (done(s)) return s;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  } while (std::chrono::steady_clock::now() < until);
  ADD_FAILURE() << "condition not met within " << timeout.count() << " ms (stop '" << s.stop << "', line " << s.line
                << ", fault '" << s.fault << "')";
  return s;
}

}  // namespace nurbsd::daemon::test
