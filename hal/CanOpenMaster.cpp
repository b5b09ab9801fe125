#include "hal/CanOpenMaster.hpp"

#include "hal/CanOpenIds.hpp"
#include "hal/CspPdo.hpp"
#include "hal/NmtMaster.hpp"

namespace nurbsd::hal {

namespace {
// Cycles of refused frames before the bus counts as lost (a full queue may drain).
constexpr std::uint64_t refused_cycles_limit = 10;
}  // namespace

CanOpenMaster::CanOpenMaster(CanBus& bus, const BusConfig& config)
    : bus_(bus),
      config_(config),
      drives_(config),
      heartbeat_(config.nodes(), config.heartbeat_timeout_ns()),
      emcy_(config.nodes()),
      sync_(bus),
      heartbeat_out_(config.master_node, std::int64_t(config.master_heartbeat_ms) * 1'000'000),
      // Per cycle each node sends one TPDO, now and then a heartbeat or EMCY; the rest waits a cycle.
      max_frames_per_cycle_(16 + 4 * config.nodes().size()),
      sdo_bus_(bus) {
  if (config.spindle) spindle_.emplace(*config.spindle);
}

CanOpenMaster::AuxiliaryReport CanOpenMaster::auxiliary_report() const {
  return {spindle_.has_value(), spindle_commanded_.load(std::memory_order_relaxed),
          spindle_actual_.load(std::memory_order_relaxed), spindle_enabled_.load(std::memory_order_relaxed),
          outputs_.load(std::memory_order_relaxed)};
}

void CanOpenMaster::seed_heartbeats(std::span<const CanFrame> heartbeats) {
  for (const auto& f : heartbeats) heartbeat_.on_frame(f, f.timestamp_ns);
}

void CanOpenMaster::raise_in_loop(const DriveFault& fault) {
  drives_.raise(fault);
  sync_fault();
}

void CanOpenMaster::sync_fault() {
  if (latch_.latched() && !drives_.faulted()) drives_.raise(latch_.get());
  // Before the fault is published: whoever sees the fault must also see that a stop along the path
  // runs (the daemon keeps the job until it ends).
  stopping_on_path_.store(drives_.stopping_on_path(), std::memory_order_relaxed);
  if (drives_.faulted()) latch_.raise(drives_.fault());  // a no-op when a fault is latched already
}

void CanOpenMaster::dispatch(const CanFrame& f, const CycleContext& context) {
  ++frames_received_;
  if (f.error) return;  // the bus folds error frames into state(), checked once per cycle
  if (auto pdo = decode_tpdo1(f)) {
    if (spindle_ && pdo->node == spindle_->node()) {
      spindle_->on_feedback(pdo->statusword, pdo->position_actual);  // velocity actual in the spindle's TPDO1
      return;
    }
    if (const int d = drives_.drive_of_node(pdo->node); d >= 0)
      drives_.on_feedback(std::size_t(d), pdo->statusword, pdo->position_actual);
    return;
  }
  if (heartbeat_.on_frame(f, context.wake_time_ns)) return;
  if (sdo_bus_.offer(f)) return;
  if (auto e = emcy_.on_frame(f))
    raise_in_loop({DriveFault::Kind::emergency, e->node, e->code, e->error_register, 0, context.cycle});
}

void CanOpenMaster::apply_requests(const CycleContext& context) {
  const int r = requests_.exchange(0, std::memory_order_acq_rel);
  if (r & fault_reset_bit) {
    drives_.reset_faults();
    latch_.clear();
    refused_in_a_row_ = 0;
    nmt_stop_node_ = 0;
    // Drives a fault left in NMT Stopped or Pre-operational (0x1029) send their TPDOs again.
    bus_.send(nmt_frame(NmtCommand::start, 0));
    heartbeat_.assume_operational();
  }
  if (r & disable_bit) drives_.disable();
  if (r & quick_stop_bit) drives_.quick_stop();
  if (r & enable_bit) drives_.enable();
  if (spindle_) {
    using Goal = Cia402StateMachine::Goal;
    if (r & fault_reset_bit) spindle_->request_fault_reset();
    if (r & disable_bit) spindle_->set_goal(Goal::disabled);
    if (r & quick_stop_bit) spindle_->set_goal(Goal::quick_stop);
    if (r & enable_bit) spindle_->set_goal(Goal::operation_enabled);
  }
  if (r & auxiliary_stop_bit) aux_.spindle_rpm = 0.0, aux_.outputs = 0;
  // Last, so that a reset asked for in the same cycle cannot clear it.
  if (r & emergency_stop_bit) latch_.raise({DriveFault::Kind::emergency_stop, 0, 0, 0, 0, context.cycle});
}

void CanOpenMaster::update_spindle(const CycleContext& context) {
  if (!spindle_) return;
  spindle_->update();
  // Every fault of the machine stops the spindle on its ramp, and a fault of the spindle is one.
  if (drives_.faulted()) spindle_->set_goal(Cia402StateMachine::Goal::quick_stop);
  else if (spindle_->faulted() && spindle_->goal() == Cia402StateMachine::Goal::operation_enabled)
    raise_in_loop({DriveFault::Kind::drive_fault, spindle_->node(), 0, 0, spindle_->statusword(), context.cycle});
  aux_.spindle_actual_rpm = spindle_->actual_rpm();
  aux_.spindle_enabled = spindle_->enabled();
  spindle_actual_.store(aux_.spindle_actual_rpm, std::memory_order_relaxed);
  spindle_enabled_.store(aux_.spindle_enabled, std::memory_order_relaxed);
}

std::uint64_t CanOpenMaster::send_auxiliary(const CycleContext& context) {
  std::uint64_t refused = 0;
  if (spindle_ && spindle_->heard() && context.cycle % config_.spindle_pdo_cycles() == 0) {
    const double rpm = drives_.faulted() || !spindle_->enabled() ? 0.0 : aux_.spindle_rpm;
    refused += bus_.send(encode_rpdo1(spindle_->node(), spindle_->command(rpm))) ? 0 : 1;
    spindle_commanded_.store(rpm, std::memory_order_relaxed);
  }
  if (config_.io) {
    // A fault leaves every output off (coolant included).
    const std::uint8_t outputs = drives_.faulted() ? 0 : aux_.outputs;
    if (outputs != outputs_sent_ || ++outputs_age_ >= outputs_refresh_cycles) {
      CanFrame f;
      f.id = cob::rpdo1_base + config_.io->node;
      f.dlc = 1;
      f.data[0] = outputs;
      if (bus_.send(f)) {
        outputs_sent_ = outputs;
        outputs_age_ = 0;
        outputs_.store(outputs, std::memory_order_relaxed);
      } else {
        ++refused;
      }
    }
  }
  return refused;
}

void CanOpenMaster::read(const CycleContext& context) noexcept {
  if (!armed_) {
    heartbeat_.arm(context.wake_time_ns);
    armed_ = true;
  }
  apply_requests(context);
  CanFrame frame;
  for (std::size_t n = 0; n < max_frames_per_cycle_ && bus_.receive(frame); ++n) dispatch(frame, context);

  if (bus_.state() == BusState::bus_off) raise_in_loop({DriveFault::Kind::bus_off, 0, 0, 0, 0, context.cycle});
  const auto hb = heartbeat_.check(context.wake_time_ns);
  if (hb.kind == HeartbeatConsumer::Finding::Kind::silent)
    raise_in_loop({DriveFault::Kind::heartbeat_lost, hb.node, 0, 0, hb.silent_ns, context.cycle});
  else if (hb.kind == HeartbeatConsumer::Finding::Kind::left_operational)
    raise_in_loop({DriveFault::Kind::left_operational, hb.node, 0, 0, std::int64_t(hb.state), context.cycle});

  sync_fault();
  drives_.set_homing(homing_hold_.load(std::memory_order_relaxed), homing_start_.load(std::memory_order_relaxed));
  drives_.update(context.cycle);
  update_spindle(context);
  sync_fault();
  enabled_.store(drives_.joints().enabled && (!spindle_ || spindle_->enabled()), std::memory_order_relaxed);
  if (!heard_all_.load(std::memory_order_relaxed)) {
    bool all = true;
    for (std::size_t d = 0; d < drives_.drive_count(); ++d) all = all && drives_.heard(d);
    if (all) heard_all_.store(true, std::memory_order_release);
  }
}

void CanOpenMaster::write(const CycleContext& context) noexcept {
  sync_fault();  // the controller may have raised one (queue starved, kinematics)
  drives_.finish(context.cycle);
  if (drives_.fault().kind == DriveFault::Kind::tpdo_missing && nmt_stop_node_ != drives_.fault().node) {
    nmt_stop_node_ = drives_.fault().node;
    bus_.send(nmt_frame(NmtCommand::stop, nmt_stop_node_));
  }
  std::uint64_t refused = sync_.send() ? 0 : 1;
  if (heartbeat_out_.due(context.wake_time_ns)) refused += bus_.send(heartbeat_out_.frame()) ? 0 : 1;
  for (std::size_t d = 0; d < drives_.drive_count(); ++d) {
    // Until a drive has reported its position there is no target that would not move it.
    if (!drives_.heard(d)) continue;
    refused += bus_.send(encode_rpdo1(drives_.node(d), drives_.command(d))) ? 0 : 1;
  }
  refused += send_auxiliary(context);
  refused_in_a_row_ = refused ? refused_in_a_row_ + 1 : 0;
  if (refused_in_a_row_ >= refused_cycles_limit)
    raise_in_loop({DriveFault::Kind::send_failed, 0, 0, 0, std::int64_t(refused), context.cycle});
  sync_fault();
}

}  // namespace nurbsd::hal
