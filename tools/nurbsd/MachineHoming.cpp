#include "tools/nurbsd/MachineHoming.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "hal/Cia402Homing.hpp"

namespace nurbsd::daemon {

namespace {

std::uint32_t counts_per_s(double units, double counts_per_unit) {
  return std::uint32_t(std::lround(std::min(std::abs(units * counts_per_unit), 4e9)));
}

// The drives' homing of one step; joints with an absolute encoder have none.
std::vector<hal::DriveHoming> drive_homing(const machine::HomingPlan& plan, const hal::BusConfig& bus,
                                           const std::vector<std::size_t>& step) {
  std::vector<hal::DriveHoming> drives;
  for (std::size_t j : step) {
    const machine::JointHoming& h = plan.joints[j];
    if (!h.method) continue;
    for (std::size_t d = 0; d < bus.drives.size(); ++d) {
      const hal::DriveMapping& m = bus.drives[d];
      if (m.joint_index != j) continue;
      const auto home = m.to_counts(h.position);
      if (!home) throw std::runtime_error(fmt::format("joint '{}': home {} does not fit drive {}'s counts", m.joint, h.position, m.node));
      drives.push_back({d, std::int8_t(*h.method), counts_per_s(h.search_speed, m.counts_per_unit),
                        counts_per_s(h.zero_speed, m.counts_per_unit), counts_per_s(h.acceleration, m.counts_per_unit), *home});
    }
  }
  return drives;
}

}  // namespace

MachineHoming::MachineHoming(const machine::MachineFile& machine, hal::CanOpenMaster& master)
    : machine_(machine), master_(master), plan_(machine.homing),
      homed_(std::size_t(machine.kinematics.kinematics->joint_count()), false) {}

std::string MachineHoming::names(bool homed) const {
  if (!plan_) return {};
  const std::lock_guard lock(mutex_);
  std::string out;
  const auto joints = machine_.kinematics.kinematics->joints();
  for (std::size_t j = 0; j < homed_.size(); ++j) {
    if (homed_[j] != homed) continue;
    if (!out.empty()) out += ',';
    out += joints[j].name;
  }
  return out;
}

std::string MachineHoming::refusal() const {
  if (!required()) return {};
  if (running()) return "homing is running";
  const std::string missing = not_homed_names();
  return missing.empty() ? std::string{} : "the machine is not homed (" + missing + "): home first";
}

std::vector<std::vector<std::size_t>> MachineHoming::steps_for(const std::string& axes, std::string& error) const {
  if (axes.empty()) return plan_->steps;
  const auto joints = machine_.kinematics.kinematics->joints();
  std::vector<std::vector<std::size_t>> steps;
  for (const auto& step : plan_->steps) {
    for (std::size_t j : step) {
      if (joints[j].name == axes || machine::axis_label(machine_.kinematics, j) == axes) {
        steps.push_back(step);
        break;
      }
    }
  }
  if (steps.empty()) {
    std::string known;
    for (std::size_t j = 0; j < joints.size(); ++j) {
      const std::string label = machine::axis_label(machine_.kinematics, j);
      known += (j ? ", " : "") + (label == joints[j].name ? label : label + " (" + joints[j].name + ")");
    }
    error = fmt::format("home '{}': no such axis or joint (expected one of {}, or nothing for all)", axes, known);
  }
  return steps;
}

ExecutorResult MachineHoming::begin(const std::string& axes) {
  if (!plan_) return ExecutorResult::failure(machine_.path.string() + " has no [homing]: this machine is not homed");
  if (running()) return ExecutorResult::failure("homing is running already");
  std::string error;
  auto steps = steps_for(axes, error);
  if (steps.empty()) return ExecutorResult::failure(error);
  if (thread_.joinable()) thread_.join();
  cancel_.store(false);
  {
    const std::lock_guard lock(mutex_);
    result_.reset();
    for (const auto& step : steps)
      for (std::size_t j : step) homed_[j] = false;  // homed again, from scratch
  }
  running_.store(true);
  const std::size_t count = steps.size();
  thread_ = std::thread([this, steps = std::move(steps)]() mutable { run(std::move(steps)); });
  return {true, fmt::format("homing {} in {} step(s)", axes.empty() ? "every joint" : "'" + axes + "'", count)};
}

void MachineHoming::run(std::vector<std::vector<std::size_t>> steps) {
  std::string failure;
  try {
    hal::Cia402Homing homing(master_, *machine_.bus);
    const auto joints = machine_.kinematics.kinematics->joints();
    for (const auto& step : steps) {
      std::string names;
      for (std::size_t j : step) names += (names.empty() ? "" : ", ") + joints[j].name;
      spdlog::info("homing {}", names);
      homing.home(drive_homing(*plan_, *machine_.bus, step), &cancel_);
      const std::lock_guard lock(mutex_);
      for (std::size_t j : step) homed_[j] = true;
      spdlog::info("homed {}", names);
    }
  } catch (const std::exception& e) {
    // Cancelled (abort, e-stop): the step is not homed, and no fault of its own.
    if (cancel_.load()) {
      spdlog::info("homing cancelled: {}", e.what());
    } else {
      failure = e.what();
      spdlog::error("homing: {}", failure);
    }
  }
  {
    const std::lock_guard lock(mutex_);
    result_ = failure;
  }
  running_.store(false);
}

std::optional<std::string> MachineHoming::take_result() {
  if (running()) return std::nullopt;
  const std::lock_guard lock(mutex_);
  std::optional<std::string> r = std::move(result_);
  result_.reset();
  return r;
}

void MachineHoming::stop() {
  cancel();
  if (thread_.joinable()) thread_.join();
}

}  // namespace nurbsd::daemon
