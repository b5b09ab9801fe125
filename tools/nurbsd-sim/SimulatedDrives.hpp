#pragma once
// nurbsd-sim's `--bus sim`: one simulated CiA 402 drive (nurbsd_drive_sim) per [[drives]] node on
// an in-process loopback segment, served by a thread of their own, standing at the given joint
// positions at power-on; the [spindle] drive and the [io] node beside them. The master gets the
// segment's other end.
#include <memory>
#include <span>
#include <thread>

#include "hal/BusConfig.hpp"
#include "hal/LoopbackCanBus.hpp"
#include "tools/machine-file/HomingPlan.hpp"
#include "tools/nurbs-drive-sim/DriveSimulator.hpp"

namespace nurbsd::daemon {

class SimulatedDrives {
 public:
  // joints: one value per [[joints]] entry, mm or deg. Throws std::invalid_argument when a position
  // does not fit the drive's counts.
  // homing: the machine's, if any: a joint homed on a limit switch (17 / 18) gets a simulated switch
  // at its home position.
  SimulatedDrives(const hal::BusConfig& config, std::span<const double> joints,
                  const machine::HomingPlan* homing = nullptr);
  ~SimulatedDrives();
  SimulatedDrives(const SimulatedDrives&) = delete;
  SimulatedDrives& operator=(const SimulatedDrives&) = delete;

  std::shared_ptr<hal::CanBus> master_end() const { return master_end_; }
  // Another node on the segment (tests: an independent peer that injects faults over SDO).
  std::shared_ptr<hal::CanBus> attach() const { return segment_->attach(); }

 private:
  std::shared_ptr<hal::LoopbackSegment> segment_;
  std::shared_ptr<hal::CanBus> drives_end_;
  std::shared_ptr<hal::CanBus> master_end_;
  std::unique_ptr<drive_sim::DriveSimulator> simulator_;
  std::jthread thread_;
};

}  // namespace nurbsd::daemon
