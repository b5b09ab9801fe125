#include "tools/nurbs-drive-sim/DriveSimulator.hpp"

#include <time.h>

namespace nurbsd::drive_sim {

DriveSimulator::DriveSimulator(hal::CanBus& bus, const std::vector<DriveSettings>& drives, DriveRecorder* recorder,
                               const std::vector<std::uint8_t>& io_nodes)
    : bus_(bus) {
  for (const DriveSettings& settings : drives) drives_.push_back(std::make_unique<SimulatedDrive>(settings, bus, recorder));
  for (std::uint8_t node : io_nodes) io_nodes_.push_back(std::make_unique<SimulatedIoNode>(node, bus, recorder));
}

std::int64_t DriveSimulator::monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return std::int64_t(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

void DriveSimulator::power_on(std::int64_t now_ns) {
  for (auto& drive : drives_) drive->power_on(now_ns);
  for (auto& io : io_nodes_) io->power_on(now_ns);
}

void DriveSimulator::process(std::int64_t now_ns) {
  hal::CanFrame frame;
  while (bus_.receive(frame)) {
    for (auto& drive : drives_) drive->handle(frame, now_ns);
    for (auto& io : io_nodes_) io->handle(frame, now_ns);
  }
  for (auto& drive : drives_) drive->tick(now_ns);
  for (auto& io : io_nodes_) io->tick(now_ns);
}

void DriveSimulator::poll() {
  bus_.wait_readable(kTimerResolutionNs);
  process(monotonic_ns());
}

void DriveSimulator::run(const std::atomic<bool>& stop) {
  while (!stop.load(std::memory_order_relaxed)) poll();
}

void DriveSimulator::run(std::stop_token stop) {
  while (!stop.stop_requested()) poll();
}

SimulatedIoNode* DriveSimulator::find_io(std::uint8_t node_id) {
  for (auto& io : io_nodes_) {
    if (io->node_id() == node_id) return io.get();
  }
  return nullptr;
}

SimulatedDrive* DriveSimulator::find(std::uint8_t node_id) {
  for (auto& drive : drives_) {
    if (drive->node_id() == node_id) return drive.get();
  }
  return nullptr;
}

}  // namespace nurbsd::drive_sim
