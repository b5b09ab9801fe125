#include "tools/nurbsd-sim/SimulatedDrives.hpp"

#include <stdexcept>

#include <fmt/format.h>

namespace nurbsd::daemon {

SimulatedDrives::SimulatedDrives(const hal::BusConfig& config, std::span<const double> joints,
                                 const machine::HomingPlan* homing)
    : segment_(hal::LoopbackSegment::create()), drives_end_(segment_->attach()), master_end_(segment_->attach()) {
  std::vector<drive_sim::DriveSettings> drives;
  for (const hal::DriveMapping& m : config.drives) {
    drive_sim::DriveSettings s;
    s.node_id = m.node;
    const auto counts = m.to_counts(joints[m.joint_index]);
    if (!counts)
      throw std::invalid_argument(fmt::format("simulated drive {}: joint {} at {} does not fit its counts", m.node,
                                              m.joint, joints[m.joint_index]));
    s.initial_position = *counts;
    if (homing && m.joint_index < homing->joints.size()) {
      const machine::JointHoming& h = homing->joints[m.joint_index];
      const auto at = m.to_counts(h.position);
      if (h.method == 17) s.negative_limit_switch = at;
      if (h.method == 18) s.positive_limit_switch = at;
    }
    drives.push_back(s);
  }
  if (config.spindle) {
    drive_sim::DriveSettings spindle;
    spindle.node_id = config.spindle->node;
    drives.push_back(spindle);
  }
  std::vector<std::uint8_t> io_nodes;
  if (config.io) io_nodes.push_back(config.io->node);
  simulator_ = std::make_unique<drive_sim::DriveSimulator>(*drives_end_, drives, nullptr, io_nodes);
  simulator_->power_on(drive_sim::DriveSimulator::monotonic_ns());
  thread_ = std::jthread([this](std::stop_token stop) { simulator_->run(stop); });
}

SimulatedDrives::~SimulatedDrives() {
  thread_.request_stop();
  if (thread_.joinable()) thread_.join();
}

}  // namespace nurbsd::daemon
