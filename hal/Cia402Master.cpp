#include "hal/Cia402Master.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace nurbsd::hal {

using Goal = Cia402StateMachine::Goal;

namespace {
constexpr std::uint16_t homing_start_bit = 1u << 4;  // CiA 402-2: controlword bit 4 in homing mode
}  // namespace

Cia402Master::Cia402Master(const BusConfig& config)
    : config_(config),
      drives_(config.drives.size()),
      actual_(config.joints.size(), 0.0),
      target_(config.joints.size(), 0.0),
      drives_per_joint_(config.joints.size(), 0),
      first_drive_of_joint_(config.joints.size(), -1) {
  drive_of_node_.fill(-1);
  for (std::size_t d = 0; d < config_.drives.size(); ++d) {
    const std::size_t j = config_.drives[d].joint_index;
    drive_of_node_[config_.drives[d].node & 0x7F] = int(d);
    ++drives_per_joint_[j];
    if (first_drive_of_joint_[j] < 0) first_drive_of_joint_[j] = int(d);
  }
  io_.actual = actual_;
  io_.target = target_;
  std::vector<int> alone(config_.joints.size());
  for (std::size_t j = 0; j < alone.size(); ++j) alone[j] = int(j);
  set_joint_groups(alone);
  for (std::size_t d = 0; d < config_.drives.size(); ++d) {
    // Twice the distance at the drive's velocity limit, plus a count of rounding.
    const double limit = 2.0 * config_.drives[d].max_velocity_counts_s / config_.cycle_hz + 1.0;
    drives_[d].step_limit = config_.drives[d].max_velocity_counts_s ? std::int32_t(std::min(limit, 2e9)) : 0;
  }
}

void Cia402Master::set_joint_groups(const std::vector<int>& group) {
  group_of_joint_ = group;
  drives_per_group_.assign(config_.joints.size(), 0);
  for (const auto& m : config_.drives) ++drives_per_group_[std::size_t(group_of_joint_[m.joint_index])];
}

void Cia402Master::set_goal(Goal goal) {
  for (auto& d : drives_) {
    if (d.machine.goal() != goal) d.reached_enabled = false;
    d.machine.set_goal(goal);
  }
}

void Cia402Master::enable() {
  if (!faulted()) set_goal(Goal::operation_enabled);
}

void Cia402Master::quick_stop() { set_goal(Goal::quick_stop); }
void Cia402Master::disable() { set_goal(Goal::disabled); }

void Cia402Master::reset_faults() {
  fault_ = DriveFault{};
  io_.faulted = false;
  io_.stopping_on_path = false;
  set_goal(Goal::disabled);
  for (auto& d : drives_) {
    d.machine.request_fault_reset();
    d.resetting = fault_reset_grace_cycles;
    d.silent_cycles = 0;  // a drive the fault silenced (NMT Stop) gets its timeout afresh
    d.jump = 0;
  }
}

void Cia402Master::raise(const DriveFault& fault) {
  if (faulted()) {
    // A second drive failing during a stop along the path: the path cannot be trusted any more.
    if (io_.stopping_on_path && fault.node != fault_.node) {
      io_.stopping_on_path = false;
      quick_stop();
    }
    return;
  }
  fault_ = fault;
  io_.faulted = true;
  io_.enabled = false;
  // Two motors on one joint (or on coupled joints) cannot be stopped apart: a fault on one stops all at once.
  const int d = drive_of_node(fault.node);
  const bool shared_joint =
      d >= 0 && drives_per_group_[std::size_t(group_of_joint_[config_.drives[std::size_t(d)].joint_index])] > 1;
  if (io_.path_stop_possible && planner_can_stop(fault.kind) && !shared_joint) {
    io_.stopping_on_path = true;
    io_.path_stopped = false;
    path_stop_cycles_left_ = std::int64_t(path_stop_timeout_s * config_.cycle_hz);
    // The drive that failed stops by itself (or on its quick-stop ramp); the others follow the path.
    if (d >= 0) drives_[std::size_t(d)].machine.set_goal(Goal::quick_stop);
    return;
  }
  quick_stop();
}

void Cia402Master::set_homing(std::uint64_t hold, std::uint64_t start) {
  const std::uint64_t changed = hold ^ homing_hold_;
  for (std::size_t i = 0; i < drives_.size() && i < 64; ++i) {
    if (!((changed >> i) & 1u)) continue;
    // Following error counts afresh from the targets sent after the change; the homing's new zero is no jump.
    drives_[i].enabled_sends = 0;
    drives_[i].jump = 0;
  }
  homing_hold_ = hold;
  homing_start_ = start & hold;
}

void Cia402Master::watch_path_stop(std::int64_t cycle) {
  if (!io_.stopping_on_path) return;
  if (io_.path_stopped || --path_stop_cycles_left_ <= 0) {
    (void)cycle;
    io_.stopping_on_path = false;
    quick_stop();  // at rest already: the quick stop only takes the drives out of Operation enabled
  }
}

void Cia402Master::watch_feedback(std::size_t i, std::int64_t cycle) {
  auto& d = drives_[i];
  d.silent_cycles = d.fresh ? 0 : d.silent_cycles + 1;
  d.unheard_cycles = d.fresh ? 0 : d.unheard_cycles + 1;
  if (d.silent_cycles > int(config_.tpdo_timeout_cycles))
    raise({DriveFault::Kind::tpdo_missing, node(i), 0, 0, d.silent_cycles, cycle, config_.tpdo_timeout_cycles});
  if (d.jump) raise({DriveFault::Kind::position_jump, node(i), 0, 0, d.jump, cycle, d.step_limit});
  d.jump = 0;
}

void Cia402Master::on_feedback(std::size_t drive, std::uint16_t statusword, std::int32_t position_actual) {
  auto& d = drives_[drive];
  if (d.heard && d.step_limit && !homing(drive)) {
    // One TPDO per SYNC: since the last one the drive moved at most one cycle per SYNC missed (a fault
    // reset in between, which restarts the TPDO timeout, does not shorten that time).
    const std::int64_t change = std::llabs(std::int64_t(position_actual) - d.actual);
    if (change > std::int64_t(d.step_limit) * (1 + std::int64_t(d.unheard_cycles)) && change > d.jump) d.jump = change;
  }
  d.statusword = statusword;
  d.actual = position_actual;
  d.heard = true;
  d.fresh = true;
}

bool Cia402Master::all_enabled() const {
  if (homing_hold_) return false;  // the controller holds while a drive homes
  for (const auto& d : drives_) {
    if (!d.heard || d.machine.goal() != Goal::operation_enabled || d.machine.state() != Cia402State::operation_enabled)
      return false;
  }
  return true;
}

void Cia402Master::watch_following_error(std::size_t i, std::int64_t cycle) {
  const auto& d = drives_[i];
  if (!d.fresh || d.enabled_sends < following_error_lag || d.machine.state() != Cia402State::operation_enabled ||
      homing(i))
    return;
  const std::int32_t target = d.sent[(d.sends - following_error_lag) % d.sent.size()];
  const std::int64_t error = std::llabs(std::int64_t(d.actual) - target);
  if (error > std::int64_t(config_.following_error_window))
    raise({DriveFault::Kind::following_error, node(i), 0, 0, error, cycle, config_.following_error_window});
}

void Cia402Master::watch_gantry_skew(std::int64_t cycle) {
  for (std::size_t i = 0; i < drives_.size(); ++i) {
    const auto& m = config_.drives[i];
    const auto first = std::size_t(first_drive_of_joint_[m.joint_index]);
    if (first == i || !drives_[i].heard || !drives_[first].heard) continue;
    // The first drive's position as this drive's counts: the skew in this motor's own units.
    const double skew = m.to_joint(drives_[i].actual) - config_.drives[first].to_joint(drives_[first].actual);
    const auto counts = std::int64_t(std::abs(skew) * m.counts_per_unit + 0.5);
    if (counts > std::int64_t(config_.following_error_window))
      raise({DriveFault::Kind::gantry_skew, node(i), 0, 0, counts, cycle, config_.following_error_window});
  }
}

void Cia402Master::update(std::int64_t cycle) {
  for (std::size_t i = 0; i < drives_.size(); ++i) {
    auto& d = drives_[i];
    if (!d.heard) continue;
    d.machine.step(d.statusword);
    const auto s = d.machine.state();
    const bool in_fault = s == Cia402State::fault || s == Cia402State::fault_reaction_active;
    d.resetting = in_fault && d.resetting > 0 ? d.resetting - 1 : 0;
    if (in_fault && d.resetting == 0) raise({DriveFault::Kind::drive_fault, node(i), 0, 0, d.statusword, cycle});
    if (d.machine.goal() == Goal::operation_enabled && s == Cia402State::operation_enabled) d.reached_enabled = true;
    if (d.reached_enabled && d.machine.goal() == Goal::operation_enabled && s != Cia402State::operation_enabled &&
        !in_fault)
      raise({DriveFault::Kind::left_operation_enabled, node(i), 0, 0, d.statusword, cycle});
    watch_feedback(i, cycle);
    watch_following_error(i, cycle);
    d.fresh = false;
  }
  watch_gantry_skew(cycle);
  watch_path_stop(cycle);
  for (auto& a : actual_) a = 0;
  for (std::size_t i = 0; i < drives_.size(); ++i) {
    const auto& m = config_.drives[i];
    actual_[m.joint_index] += m.to_joint(drives_[i].actual) / drives_per_joint_[m.joint_index];
  }
  io_.enabled = !faulted() && all_enabled();
  if (!io_.enabled && !io_.stopping_on_path) target_ = actual_;  // same size: copies, no allocation
}

void Cia402Master::finish(std::int64_t cycle) {
  const bool follow = !faulted() && all_enabled();
  for (std::size_t i = 0; i < drives_.size(); ++i) {
    auto& d = drives_[i];
    std::int32_t target = d.actual;  // hold
    const bool on_path = io_.stopping_on_path && d.machine.goal() == Goal::operation_enabled &&
                         d.machine.state() == Cia402State::operation_enabled;
    if (follow || on_path) {
      if (auto counts = config_.drives[i].to_counts(target_[config_.drives[i].joint_index])) {
        target = *counts;
      } else {
        raise({DriveFault::Kind::target_out_of_range, node(i), 0, 0, std::int64_t(i), cycle});
      }
    }
    // A fault raised above has already turned every controlword into the stop (set_goal acts at once).
    std::uint16_t cw = d.heard ? d.machine.controlword() : controlword::disable_voltage;
    if (i < 64 && ((homing_start_ >> i) & 1u) && d.machine.state() == Cia402State::operation_enabled) cw |= homing_start_bit;
    d.command = {cw, target};
    d.sent[d.sends % d.sent.size()] = target;
    ++d.sends;
    d.enabled_sends = d.machine.state() == Cia402State::operation_enabled ? d.enabled_sends + 1 : 0;
  }
}

}  // namespace nurbsd::hal
