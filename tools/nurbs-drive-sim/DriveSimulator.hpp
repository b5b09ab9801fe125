#pragma once
// A set of simulated drives (and digital I/O nodes) sharing one CAN bus, as the nurbs-drive-sim
// executable and the daemon's `--bus sim` run them: every frame from the bus goes to every node,
// and the nodes' timers run between frames.
#include <atomic>
#include <cstdint>
#include <memory>
#include <stop_token>
#include <vector>

#include "hal/CanBus.hpp"
#include "tools/nurbs-drive-sim/DriveRecorder.hpp"
#include "tools/nurbs-drive-sim/DriveSettings.hpp"
#include "tools/nurbs-drive-sim/SimulatedDrive.hpp"
#include "tools/nurbs-drive-sim/SimulatedIoNode.hpp"

namespace nurbsd::drive_sim {

class DriveSimulator {
 public:
  // How long poll() waits for a frame at most, which bounds the timers' resolution.
  static constexpr std::int64_t kTimerResolutionNs = 1'000'000;

  // recorder may be null. io_nodes: node-IDs of CiA 401 I/O modules beside the drives.
  DriveSimulator(hal::CanBus& bus, const std::vector<DriveSettings>& drives, DriveRecorder* recorder,
                 const std::vector<std::uint8_t>& io_nodes = {});

  // Boots every drive (boot-up messages).
  void power_on(std::int64_t now_ns);
  // Handles every frame waiting on the bus, then runs the timers, all at time now_ns.
  void process(std::int64_t now_ns);
  // Waits for traffic (at most kTimerResolutionNs), then process() at the monotonic clock.
  void poll();
  // poll() until stop is set.
  void run(const std::atomic<bool>& stop);
  // poll() until stop is requested: the body of a std::jthread for an embedded `--bus sim`.
  void run(std::stop_token stop);

  std::size_t size() const { return drives_.size(); }
  SimulatedDrive& drive(std::size_t i) { return *drives_[i]; }
  // The drive with this node-ID, or null.
  SimulatedDrive* find(std::uint8_t node_id);
  // The I/O node with this node-ID, or null.
  SimulatedIoNode* find_io(std::uint8_t node_id);

  static std::int64_t monotonic_ns();

 private:
  hal::CanBus& bus_;
  std::vector<std::unique_ptr<SimulatedDrive>> drives_;
  std::vector<std::unique_ptr<SimulatedIoNode>> io_nodes_;
};

}  // namespace nurbsd::drive_sim
