#include "tools/nurbs-drive-sim/SimulatedDrive.hpp"

#include <cmath>
#include <limits>
#include <span>
#include <string>

#include <fmt/format.h>

#include "tools/nurbs-drive-sim/DriveDictionary.hpp"

namespace nurbsd::drive_sim {

namespace {
namespace o = object;

// Error register 0x1001 bits for an EMCY code (CiA 301 table "Emergency error codes").
std::uint8_t error_register_bits(std::uint16_t code) {
  std::uint8_t bits = 0x01;  // generic error
  switch (code >> 12) {
    case 0x2: bits |= 0x02; break;  // current
    case 0x3: bits |= 0x04; break;  // voltage
    case 0x4: bits |= 0x08; break;  // temperature
    case 0x8: bits |= ((code >> 8) & 0xF) <= 2 ? 0x10 : 0x20; break;  // communication : device profile
    case 0xF: bits |= 0x80; break;  // manufacturer specific
    default: break;
  }
  return bits;
}

bool quick_stop_option_supported(std::int64_t v) { return v == 0 || v == 1 || v == 2 || v == 5 || v == 6; }
}  // namespace

SimulatedDrive::SimulatedDrive(const DriveSettings& settings, hal::CanBus& bus, DriveRecorder* recorder)
    : settings_(settings),
      bus_(bus),
      recorder_(recorder),
      dictionary_(settings.node_id),
      sdo_(dictionary_),
      nmt_(settings.node_id),
      motor_(settings.position_gain_per_s) {
  add_drive_objects(dictionary_, settings_);
  // Out of the box the usual CSP mapping, both synchronous (transmission type 1).
  const PdoDefaults rpdo1{true, 1, {0x6040'0010, 0x607A'0020}};
  const PdoDefaults tpdo1{true, 1, {0x6041'0010, 0x6064'0020}};
  for (unsigned n = 0; n < kPdoCount; ++n) {
    rpdos_.push_back(std::make_unique<PdoMapping>(dictionary_, PdoDirection::receive, n,
                                                  n == 0 ? rpdo1 : PdoDefaults{}));
    tpdos_.push_back(std::make_unique<PdoMapping>(dictionary_, PdoDirection::transmit, n,
                                                  n == 0 ? tpdo1 : PdoDefaults{}));
  }
  install_behaviour();
  motor_.place(settings_.initial_position);
  if (settings_.negative_limit_switch) switches_.negative = double(*settings_.negative_limit_switch);
  if (settings_.positive_limit_switch) switches_.positive = double(*settings_.positive_limit_switch);
}

void SimulatedDrive::install_behaviour() {
  ObjectDictionary& od = dictionary_;
  od.find(o::controlword, 0)->on_written = [this] { on_controlword(); };
  od.find(o::modes_of_operation, 0)->check = [](std::int64_t v) {
    return v == 0 || v == kCyclicSynchronousPosition || v == kProfileVelocity || v == kHomingMode
               ? SdoAbort::none
               : SdoAbort::invalid_value;
  };
  od.find(o::homing_method, 0)->check = [](std::int64_t v) {
    return v == 0 || HomingProcedure::supported(v) ? SdoAbort::none : SdoAbort::invalid_value;
  };
  od.find(o::modes_of_operation, 0)->on_written = [this] {
    // A homing left by a mode change stops where it is.
    homing_.interrupt();
    homing_.hold(motor_.position());
    dictionary_.set(o::modes_of_operation_display, 0, dictionary_.get(o::modes_of_operation, 0));
    motor_.start_following();
    publish();
  };
  od.find(o::quick_stop_option_code, 0)->check = [](std::int64_t v) {
    return quick_stop_option_supported(v) ? SdoAbort::none : SdoAbort::invalid_value;
  };
  od.find(o::fault_reaction_option_code, 0)->check = [](std::int64_t v) {
    return v >= 0 && v <= 2 ? SdoAbort::none : SdoAbort::invalid_value;
  };
  od.find(o::producer_heartbeat_time, 0)->on_written = [this] { nmt_.restart_heartbeat(now_ns_); };
  for (std::uint8_t sub = 1; sub <= HeartbeatConsumer::kEntries; ++sub) {
    ObjectEntry* entry = od.find(o::consumer_heartbeat_time, sub);
    // CiA 301: two entries with a time for the same producer are refused (0x06040043).
    entry->check = [this, sub](std::int64_t v) {
      const auto node = HeartbeatConsumer::producer_of(std::uint32_t(v));
      for (std::uint8_t other = 1; node && other <= HeartbeatConsumer::kEntries; ++other) {
        if (other != sub && HeartbeatConsumer::producer_of(std::uint32_t(dictionary_.get(o::consumer_heartbeat_time, other))) == node)
          return SdoAbort::parameter_incompatibility;
      }
      return SdoAbort::none;
    };
    entry->on_written = [this, sub] {
      consumer_.configure(sub, std::uint32_t(dictionary_.get(o::consumer_heartbeat_time, sub)));
    };
  }
  od.find(o::fault_quick_stop, 0)->on_written = [this] {
    if (dictionary_.get(o::fault_quick_stop, 0)) quick_stop_by_itself();
  };
  od.find(o::fault_position_jump, 0)->on_written = [this] { publish(); };
  // This drive consumes SYNC (bit 30 = 0) on an 11-bit identifier (bit 29 = 0).
  od.find(o::cob_id_sync, 0)->check = [](std::int64_t v) {
    return (v & 0x6000'0000) || (v & 0x7FF) == 0 ? SdoAbort::invalid_value : SdoAbort::none;
  };
  od.find(o::cob_id_emcy, 0)->check = [](std::int64_t v) {
    return (v & 0x2000'0000) ? SdoAbort::invalid_value : SdoAbort::none;
  };
  od.find(o::fault_emcy_code, 0)->on_written = [this] {
    if (auto code = std::uint16_t(dictionary_.get(o::fault_emcy_code, 0))) raise_fault(code);
  };
  od.find(o::fault_following_error, 0)->on_written = [this] { publish(); };
  od.find(o::target_position, 0)->on_written = [this] {
    // RPDO targets are recorded on reception; this is a target written over SDO.
    if (!applying_rpdo_) {
      last_target_ = std::int32_t(dictionary_.get(o::target_position, 0));
      record("target");
    }
  };
}

void SimulatedDrive::send(const hal::CanFrame& frame) {
  bus_.send(frame);  // a full transmit queue loses the frame, as a real controller would
}

void SimulatedDrive::record(const char* event, std::string_view detail) {
  if (!recorder_) return;
  recorder_->record({node_id(), sync_count_, now_ns_, last_target_, std::uint16_t(dictionary_.get(o::statusword, 0)),
                     std::int32_t(dictionary_.get(o::position_actual_value, 0))},
                    event, detail);
}

void SimulatedDrive::power_on(std::int64_t now_ns) {
  now_ns_ = now_ns;
  last_motion_ns_ = now_ns;
  machine_.power_on();
  publish();
  send(nmt_.boot(now_ns));
  apply_scheduled_faults();
}

void SimulatedDrive::reset(NmtReset kind, std::int64_t now_ns) {
  if (kind == NmtReset::application) {
    dictionary_.restore_defaults(0x0000, 0xFFFF);
    machine_.power_on();
    previous_controlword_ = 0;
    sync_count_ = 0;
    motor_.hold();
    following_error_time_s_ = 0;
    following_error_exceeded_ = false;
  } else {
    dictionary_.restore_defaults(0x1000, 0x1FFF);
  }
  for (auto& pdo : rpdos_) pdo->reload();
  for (auto& pdo : tpdos_) pdo->reload();
  consumer_.reset();  // 0x1016 is back at its defaults: nothing watched
  sync_monitored_ = false;
  pending_ = {};
  sdo_.reset();
  publish();
  send(nmt_.boot(now_ns));
  if (kind == NmtReset::application) apply_scheduled_faults();
}

void SimulatedDrive::handle(const hal::CanFrame& frame, std::int64_t now_ns) {
  now_ns_ = now_ns;
  if (frame.error || frame.extended || frame.remote) return;
  if (frame.id == 0x000) {
    const NmtState before = nmt_.state();
    const NmtReset reset_kind = nmt_.handle(frame);
    // CiA 402: NMT Stopped or a reset while the drive runs is a connection abort (0x6007).
    if (before == NmtState::operational && (nmt_.state() == NmtState::stopped || reset_kind == NmtReset::communication)) {
      record("nmt", reset_kind == NmtReset::communication ? "reset communication" : "stopped");
      apply_abort_connection(0);
    }
    if (reset_kind != NmtReset::none) reset(reset_kind, now_ns);
    return;
  }
  if (frame.dlc == 1 && frame.id > 0x700 && frame.id <= 0x77F) {
    // Heartbeats are consumed in every NMT state (CiA 301).
    if (consumer_.on_heartbeat(std::uint8_t(frame.id - 0x700), frame.data[0] & 0x7F, now_ns))
      record("heartbeat", (frame.data[0] & 0x7F) == 0 ? "boot-up" : "");
    return;
  }
  const NmtState nmt = nmt_.state();
  if (nmt == NmtState::stopped) return;  // only NMT is served in stopped
  if (frame.id == (std::uint32_t(dictionary_.get(o::cob_id_sync, 0)) & 0x7FF)) {
    on_sync(frame);
    return;
  }
  if (frame.id == sdo_.request_id()) {
    if (dictionary_.get(o::fault_stop_sdo, 0)) return;
    if (auto answer = sdo_.handle(frame, now_ns)) send(*answer);
    return;
  }
  if (nmt != NmtState::operational) return;
  for (unsigned n = 0; n < kPdoCount; ++n) {
    if (rpdos_[n]->valid() && rpdos_[n]->cob_id() == frame.id) on_rpdo(n, frame);
  }
}

void SimulatedDrive::on_rpdo(unsigned number, const hal::CanFrame& frame) {
  PdoMapping& pdo = *rpdos_[number];
  const std::span<const std::uint8_t> data(frame.data.data(), frame.dlc);
  if (frame.dlc < pdo.mapped_bytes()) {
    send_emcy(kEmcyPdoLength, std::uint8_t(dictionary_.get(o::error_register, 0) | 0x10));
    return;
  }
  if (auto target = pdo.mapped_value(o::target_position, 0, data)) {
    last_target_ = std::int32_t(*target);
    if (recorder_) {
      const std::int64_t now = now_ns_;
      now_ns_ = frame.timestamp_ns ? frame.timestamp_ns : now_ns_;  // the bus's receive time, where it has one
      record("target");
      now_ns_ = now;
    }
  }
  // A spindle's target velocity is recorded when it changes, its value the event's detail.
  if (auto velocity = pdo.mapped_value(o::target_velocity, 0, data); velocity && recorder_ && *velocity != recorded_velocity_) {
    recorded_velocity_ = *velocity;
    const std::int64_t now = now_ns_;
    now_ns_ = frame.timestamp_ns ? frame.timestamp_ns : now_ns_;
    record("target_velocity", std::to_string(*velocity));
    now_ns_ = now;
  }
  if (pdo.synchronous()) {
    pending_[number] = PendingRpdo{frame.data, frame.dlc, true};
    return;
  }
  applying_rpdo_ = true;
  pdo.unpack(data);
  applying_rpdo_ = false;
}

void SimulatedDrive::on_sync(const hal::CanFrame&) {
  if (dictionary_.get(o::fault_ignore_sync, 0)) return;
  last_sync_ns_ = now_ns_;
  if (nmt_.state() == NmtState::operational) sync_monitored_ = true;
  ++sync_count_;
  apply_scheduled_faults();
  if (nmt_.state() == NmtState::operational) {
    for (unsigned n = 0; n < kPdoCount; ++n) {
      if (!pending_[n].waiting) continue;
      pending_[n].waiting = false;
      applying_rpdo_ = true;
      rpdos_[n]->unpack(std::span<const std::uint8_t>(pending_[n].data.data(), pending_[n].dlc));
      applying_rpdo_ = false;
    }
  }
  step_motion(interpolation_period_s());
  publish();
  if (nmt_.state() != NmtState::operational) return;
  for (auto& pdo : tpdos_) {
    if (pdo->due_on_sync()) send_tpdo(*pdo);
  }
}

void SimulatedDrive::tick(std::int64_t now_ns) {
  now_ns_ = now_ns;
  const bool heartbeat_stopped = dictionary_.get(o::fault_stop_heartbeat, 0) != 0;
  const auto period_ms = std::uint16_t(dictionary_.get(o::producer_heartbeat_time, 0));
  if (auto heartbeat = nmt_.heartbeat(now_ns, period_ms); heartbeat && !heartbeat_stopped) send(*heartbeat);
  if (auto timed_out = sdo_.tick(now_ns); timed_out && !dictionary_.get(o::fault_stop_sdo, 0)) send(*timed_out);
  if (auto producer = consumer_.expired(now_ns)) lose_connection(kEmcyHeartbeat, "heartbeat_lost", *producer);
  watch_sync(now_ns);
  // Braking with no SYNC coming (the master is gone): the ramp goes on by the drive's own clock.
  const Cia402State state = machine_.state();
  const auto own_period_ns = std::int64_t(2e9 * interpolation_period_s());
  if ((state == Cia402State::quick_stop_active || state == Cia402State::fault_reaction_active) &&
      now_ns - last_motion_ns_ >= own_period_ns) {
    step_motion(double(now_ns - last_motion_ns_) * 1e-9);
    publish();
    record("motion");
  }
  if (nmt_.state() != NmtState::operational) return;
  for (auto& pdo : tpdos_) {
    if (pdo->due_on_tick(now_ns)) send_tpdo(*pdo);
  }
}

void SimulatedDrive::watch_sync(std::int64_t now_ns) {
  const auto period_us = dictionary_.get(o::communication_cycle_period, 0);
  if (!sync_monitored_ || settings_.sync_loss_cycles <= 0 || period_us <= 0) return;
  if (double(now_ns - last_sync_ns_) > settings_.sync_loss_cycles * double(period_us) * 1e3) {
    sync_monitored_ = false;  // until the next SYNC
    lose_connection(kEmcySyncLoss, "sync_lost", 0);
  }
}

void SimulatedDrive::lose_connection(std::uint16_t emcy_code, const char* event, std::uint8_t producer) {
  record(event, producer ? fmt::format("node {}", producer) : std::string());
  send_emcy(emcy_code, std::uint8_t(dictionary_.get(o::error_register, 0) | 0x11));  // generic + communication
  switch (dictionary_.get(o::error_behaviour, 1)) {
    case 0:
      if (nmt_.state() == NmtState::operational) nmt_.enter(NmtState::pre_operational);
      break;
    case 2: nmt_.enter(NmtState::stopped); break;
    default: break;
  }
  apply_abort_connection(emcy_code);
}

void SimulatedDrive::apply_abort_connection(std::uint16_t emcy_code) {
  const Cia402State before = machine_.state();
  const std::int64_t option = dictionary_.get(o::quick_stop_option_code, 0);
  switch (AbortConnection(dictionary_.get(o::abort_connection_option_code, 0))) {
    case AbortConnection::no_action: return;
    case AbortConnection::fault_signal: raise_fault(emcy_code ? emcy_code : kEmcyHeartbeat); return;
    case AbortConnection::disable_voltage: machine_.command(Cia402Command::disable_voltage, option >= 5); break;
    case AbortConnection::quick_stop: machine_.command(Cia402Command::quick_stop, option >= 5); break;
  }
  if (machine_.state() != before) after_state_change(before);
}

void SimulatedDrive::quick_stop_by_itself() {
  const Cia402State before = machine_.state();
  machine_.command(Cia402Command::quick_stop, dictionary_.get(o::quick_stop_option_code, 0) >= 5);
  if (machine_.state() != before) after_state_change(before);
}

void SimulatedDrive::send_tpdo(PdoMapping& pdo) {
  if (dictionary_.get(o::fault_stop_tpdo, 0)) return;
  hal::CanFrame frame;
  frame.id = pdo.cob_id();
  frame.dlc = pdo.pack(frame.data);
  send(frame);
  pdo.sent(now_ns_, frame.data, frame.dlc);
}

void SimulatedDrive::on_controlword() {
  const auto controlword = std::uint16_t(dictionary_.get(o::controlword, 0));
  const Cia402Command command = decode_controlword(controlword, previous_controlword_);
  const std::uint16_t previous = previous_controlword_;
  previous_controlword_ = controlword;
  const Cia402State before = machine_.state();
  const std::int64_t option = dictionary_.get(o::quick_stop_option_code, 0);
  machine_.command(command, option >= 5);
  if (machine_.state() != before) after_state_change(before);
  on_homing_start_bit(controlword, previous);
}

bool SimulatedDrive::in_homing_mode() const {
  return dictionary_.get(o::modes_of_operation_display, 0) == kHomingMode;
}

void SimulatedDrive::on_homing_start_bit(std::uint16_t controlword, std::uint16_t previous) {
  constexpr std::uint16_t start_bit = 1u << 4;
  if (!in_homing_mode()) return;
  if (machine_.state() != Cia402State::operation_enabled) {
    homing_.interrupt();
    return;
  }
  if ((controlword & start_bit) && !(previous & start_bit)) {
    const HomingParameters p{dictionary_.get(o::homing_method, 0), double(dictionary_.get(o::homing_speeds, 1)),
                             double(dictionary_.get(o::homing_speeds, 2)),
                             double(dictionary_.get(o::homing_acceleration, 0)), double(dictionary_.get(o::home_offset, 0))};
    motor_.start_following();
    homing_.start(p, motor_.position(), switches_);
    record("homing", fmt::format("method {}", p.method));
    publish();
  } else if (!(controlword & start_bit) && (previous & start_bit)) {
    homing_.interrupt();
  }
}

void SimulatedDrive::after_state_change(Cia402State before) {
  const Cia402State now = machine_.state();
  if (now == Cia402State::operation_enabled && before != now) {
    motor_.start_following();
    homing_.hold(motor_.position());
    following_error_time_s_ = 0;
  }
  if (before == Cia402State::operation_enabled && now != before) homing_.interrupt();
  // A ramp starts now, whenever the last SYNC was: with none coming it runs on the drive's clock.
  if (now == Cia402State::quick_stop_active || now == Cia402State::fault_reaction_active) last_motion_ns_ = now_ns_;
  if (now == Cia402State::quick_stop_active) {
    const std::int64_t option = dictionary_.get(o::quick_stop_option_code, 0);
    // Option 0 disables the drive function at once; 1 and 2 end in switch on disabled once stopped.
    if (option == 0 || (motor_.velocity() == 0 && option <= 2)) {
      motor_.hold();
      machine_.quick_stop_done();
    }
  }
  if (now == Cia402State::fault_reaction_active) {
    if (dictionary_.get(o::fault_reaction_option_code, 0) == 0 || motor_.velocity() == 0) {
      motor_.hold();
      machine_.fault_reaction_done();
    }
  }
  if (before == Cia402State::fault && machine_.state() == Cia402State::switch_on_disabled) clear_fault();
  if (!machine_.drive_enabled()) motor_.hold();
  publish();
  if (machine_.state() != before) record("state", to_string(machine_.state()));
}

void SimulatedDrive::step_motion(double dt) {
  last_motion_ns_ = now_ns_;
  const std::int64_t mode = dictionary_.get(o::modes_of_operation_display, 0);
  const bool csp = mode == kCyclicSynchronousPosition;
  const Cia402State state = machine_.state();
  const MotorModel::Limits limits{double(dictionary_.get(o::max_profile_velocity, 0)),
                                  double(dictionary_.get(o::max_acceleration, 0))};
  bool monitoring = false;
  if (state == Cia402State::operation_enabled && csp) {
    position_demand_ = double(dictionary_.get(o::target_position, 0));
    motor_.follow(position_demand_ - homing_.shift(), dt, limits);
    monitoring = true;
  } else if (state == Cia402State::operation_enabled && in_homing_mode()) {
    motor_.follow(homing_.step(dt, motor_.position(), switches_), dt, limits);
  } else if (state == Cia402State::operation_enabled && mode == kProfileVelocity) {
    const double target = double(dictionary_.get(o::target_velocity, 0));
    // Away from standstill on the acceleration, towards it (or through it) on the deceleration.
    const bool speeding_up = std::abs(target) > std::abs(motor_.velocity()) && target * motor_.velocity() >= 0;
    const auto ramp = speeding_up ? o::profile_acceleration : o::profile_deceleration;
    motor_.run_at(target, dt, {limits.max_velocity, double(dictionary_.get(ramp, 0))});
  } else if (state == Cia402State::quick_stop_active) {
    const std::int64_t option = dictionary_.get(o::quick_stop_option_code, 0);
    const auto ramp = option == 1 || option == 5 ? o::profile_deceleration : o::quick_stop_deceleration;
    if (motor_.brake(double(dictionary_.get(ramp, 0)), dt) && option <= 2) {
      machine_.quick_stop_done();
      after_state_change(Cia402State::quick_stop_active);
    }
  } else if (state == Cia402State::fault_reaction_active) {
    const auto ramp = dictionary_.get(o::fault_reaction_option_code, 0) == 1 ? o::profile_deceleration
                                                                                  : o::quick_stop_deceleration;
    if (motor_.brake(double(dictionary_.get(ramp, 0)), dt)) {
      machine_.fault_reaction_done();
      after_state_change(Cia402State::fault_reaction_active);
    }
  } else {
    motor_.hold();
  }
  if (!monitoring) {
    following_error_exceeded_ = false;
    following_error_time_s_ = 0;
    return;
  }
  // The injected position jump is in what the drive reports (a garbage or foreign TPDO the master has to
  // catch), not in what its own loop follows: it is no following error of the drive.
  const double jump = double(dictionary_.get(o::fault_position_jump, 0));
  const double error = position_demand_ - (double(reported_position()) - jump);
  const auto window = std::uint32_t(dictionary_.get(o::following_error_window, 0));
  // 0xFFFFFFFF switches the monitoring off (CiA 402-2 0x6065).
  following_error_exceeded_ = window != 0xFFFF'FFFF && std::abs(error) > double(window);
  if (!following_error_exceeded_) {
    following_error_time_s_ = 0;
    return;
  }
  following_error_time_s_ += dt;
  const double time_out_s = double(dictionary_.get(o::following_error_time_out, 0)) / 1000.0;
  if (following_error_time_s_ > time_out_s) raise_fault(kEmcyFollowingError);
}

void SimulatedDrive::raise_fault(std::uint16_t emcy_code) {
  const Cia402State before = machine_.state();
  if (before == Cia402State::fault_reaction_active || before == Cia402State::fault) return;  // first fault wins
  const std::uint8_t error_register = error_register_bits(emcy_code);
  dictionary_.set(o::error_code, 0, emcy_code);
  dictionary_.set(o::error_register, 0, error_register);
  send_emcy(emcy_code, error_register);
  record("emcy", fmt::format("0x{:04X}", emcy_code));
  machine_.fault_detected();
  after_state_change(before);
}

void SimulatedDrive::clear_fault() {
  dictionary_.set(o::error_code, 0, 0);
  dictionary_.set(o::error_register, 0, 0);
  dictionary_.set(o::fault_emcy_code, 0, 0);
  send_emcy(0x0000, 0);  // "error reset or no error"
}

void SimulatedDrive::send_emcy(std::uint16_t code, std::uint8_t error_register) {
  const auto cob = std::uint32_t(dictionary_.get(o::cob_id_emcy, 0));
  if ((cob & PdoMapping::kInvalid) || nmt_.state() == NmtState::stopped || nmt_.state() == NmtState::initialising)
    return;
  hal::CanFrame frame;
  frame.id = cob & 0x7FF;
  frame.dlc = 8;
  frame.data[0] = std::uint8_t(code);
  frame.data[1] = std::uint8_t(code >> 8);
  frame.data[2] = error_register;
  send(frame);
}

void SimulatedDrive::apply_scheduled_faults() {
  for (const ScheduledFault& fault : settings_.faults) {
    if (fault.at_sync != sync_count_) continue;
    switch (fault.kind) {
      case FaultKind::stop_heartbeat: dictionary_.set(o::fault_stop_heartbeat, 0, 1); break;
      case FaultKind::stop_sdo: dictionary_.set(o::fault_stop_sdo, 0, 1); break;
      case FaultKind::emcy_fault:
        dictionary_.set(o::fault_emcy_code, 0, fault.value);
        raise_fault(std::uint16_t(fault.value));
        break;
      case FaultKind::following_error: dictionary_.set(o::fault_following_error, 0, fault.value); break;
      case FaultKind::quick_stop:
        dictionary_.set(o::fault_quick_stop, 0, 1);
        quick_stop_by_itself();
        break;
      case FaultKind::stop_tpdo: dictionary_.set(o::fault_stop_tpdo, 0, 1); break;
      case FaultKind::position_jump:
        dictionary_.set(o::fault_position_jump, 0, fault.value);
        publish();
        break;
      case FaultKind::ignore_sync: dictionary_.set(o::fault_ignore_sync, 0, 1); break;
    }
    record("injected", to_string(fault.kind));
  }
}

std::int32_t SimulatedDrive::reported_position() const {
  // The injected following error is a lag between motor and encoder that the loop cannot see.
  const double lag = double(dictionary_.get(o::fault_following_error, 0));
  const double jump = double(dictionary_.get(o::fault_position_jump, 0));
  const double reported = std::round(motor_.position() + homing_.shift() - lag + jump);
  constexpr double lo = std::numeric_limits<std::int32_t>::min();
  constexpr double hi = std::numeric_limits<std::int32_t>::max();
  return std::int32_t(reported < lo ? lo : reported > hi ? hi : reported);  // an int32 encoder wraps; this one saturates
}

void SimulatedDrive::publish() {
  const bool following = machine_.state() == Cia402State::operation_enabled &&
                         dictionary_.get(o::modes_of_operation_display, 0) == kCyclicSynchronousPosition;
  const std::int32_t actual = reported_position();
  if (!following) position_demand_ = actual;
  dictionary_.set(o::position_actual_value, 0, actual);
  dictionary_.set(o::position_demand_value, 0, std::int64_t(std::llround(position_demand_)));
  dictionary_.set(o::velocity_actual_value, 0, std::int64_t(std::llround(motor_.velocity())));
  dictionary_.set(o::following_error_actual_value, 0,
                  following ? std::int64_t(std::llround(position_demand_)) - actual : 0);
  std::uint16_t statusword = machine_.statusword_bits() | 0x0200;  // bit 9 remote: controlled over the bus
  if (motor_.limited()) statusword |= 0x0800;                      // bit 11 internal limit active
  if (following) statusword |= 0x1000;                             // bit 12 (CSP): drive follows the target
  if (following_error_exceeded_) statusword |= 0x2000;             // bit 13 (CSP): following error
  if (machine_.state() == Cia402State::operation_enabled && in_homing_mode()) statusword |= homing_.status_bits();
  if (machine_.state() == Cia402State::operation_enabled &&
      dictionary_.get(o::modes_of_operation_display, 0) == kProfileVelocity) {
    const double target = double(dictionary_.get(o::target_velocity, 0));
    if (std::abs(motor_.velocity() - target) < 0.5) statusword |= 0x0400;  // bit 10 (PV): target reached
    if (std::abs(motor_.velocity()) < 0.5) statusword |= 0x1000;           // bit 12 (PV): speed is zero
  }
  dictionary_.set(o::statusword, 0, statusword);
}

double SimulatedDrive::interpolation_period_s() const {
  const double value = double(dictionary_.get(o::interpolation_time_period, 1));
  const auto exponent = int(dictionary_.get(o::interpolation_time_period, 2));
  return value * std::pow(10.0, exponent);
}

}  // namespace nurbsd::drive_sim
