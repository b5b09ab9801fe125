#include "tools/nurbsd/MotionJobExecutor.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "hal/CanControllerRestart.hpp"
#include "hal/DriveStartup.hpp"
#include "interp/ProgramPathSource.hpp"

namespace nurbsd::daemon {

namespace {

// A machine standing this close to the program's start (mm) starts exactly there, so that the
// job's setpoints are those nurbs-plan computes for the program.
constexpr double at_start_mm = 0.01;

// Joints whose motion moves the tool the same way (parallel Jacobian columns: a dual-motor gantry's
// two Y motors) are coupled: a drive fault on one must stop the other with it, never along the path.
// Judged at a pose away from the singularities (where two joints of a robot line up for a moment).
std::vector<int> coupled_joint_groups(const kinematics::Kinematics& k) {
  kinematics::JointVector q(k.joint_count());
  for (int j = 0; j < k.joint_count(); ++j) q[j] = 0.3 + 0.17 * j;
  kinematics::Jacobian jac;
  k.jacobian(q, jac);
  std::vector<int> group(std::size_t(k.joint_count()));
  for (int i = 0; i < k.joint_count(); ++i) {
    group[std::size_t(i)] = i;
    for (int j = 0; j < i; ++j) {
      const double a = jac.col(i).norm(), b = jac.col(j).norm();
      if (a > 0 && b > 0 && std::abs(jac.col(i).dot(jac.col(j))) > (1 - 1e-9) * a * b) {
        group[std::size_t(i)] = group[std::size_t(j)];
        break;
      }
    }
  }
  return group;
}

void check_joints_match(const machine::MachineFile& machine, const hal::BusConfig& bus) {
  const auto joints = machine.kinematics.kinematics->joints();
  bool same = joints.size() == bus.joints.size();
  for (std::size_t j = 0; same && j < joints.size(); ++j) same = joints[j].name == bus.joints[j];
  if (!same)
    throw std::runtime_error(fmt::format("{}: the kinematics' joints and the [[joints]] the drives name differ",
                                         machine.path.string()));
}

// The daemon drives what [bus] and [[drives]] describe; offline planning needs neither.
const hal::BusConfig& bus_of(const machine::MachineFile& machine) {
  if (!machine.bus)
    throw std::runtime_error(fmt::format("{}: no [bus] and [[drives]]: the daemon needs them to drive the machine",
                                         machine.path.string()));
  return *machine.bus;
}

}  // namespace

MotionJobExecutor::MotionJobExecutor(std::shared_ptr<const machine::MachineFile> machine, const BusSpec& bus,
                                     const DriveBusOpener& open_bus, Options options)
    : machine_file_(std::move(machine)),
      machine_(*machine_file_),
      bus_config_(bus_of(machine_)),
      options_(options),
      bus_spec_(bus),
      fault_hook_(PlannerFaultHook::from_environment()) {
  check_joints_match(machine_, bus_config_);
  if (fault_hook_.kind != PlannerFaultHook::Kind::none)
    spdlog::warn("TEST HOOK NURBSD_TEST_PLANNER_FAULT: {}; never set it on a machine", fault_hook_.describe());
  const Eigen::Vector3d start = interp::start_position(machine_.interpreter);
  offset_mm_ = start - machine_.interpreter.start_mm;
  DriveBus opened = open_bus(machine_, bus);
  drives_ = std::move(opened.drives);
  bus_ = std::move(opened.bus);
  spdlog::info("bringing up {} drive(s) on {}", bus_config_.drives.size(), bus_->name());
  const hal::BroughtUp up = hal::bring_up_drives(*bus_, bus_config_);
  master_ = std::make_unique<hal::CanOpenMaster>(*bus_, up.config);
  master_->seed_heartbeats(up.heartbeats);
  master_->set_joint_groups(coupled_joint_groups(*machine_.kinematics.kinematics));
  const auto lead = std::max<std::size_t>(8, std::size_t(std::lround(options_.lead_s * bus_config_.cycle_hz)));
  follower_ = std::make_unique<SetpointFollower>(machine_.kinematics, 4 * lead, &master_->auxiliary());
  optional_stop_ = machine_.optional_stop;
  follower_->report_faults_to(&master_->faults());
  // The planner runs `lead` cycles ahead: a planning thread silent for as long has let the queue run dry.
  follower_->set_planner_deadline(std::int64_t(double(lead) / bus_config_.cycle_hz * 1e9), 0);
  loop_ = std::make_unique<hal::RealtimeLoop>(*master_, *follower_, hal::RealtimeLoop::Options{.hz = bus_config_.cycle_hz});
  loop_->start();
  // Where the machine stands (status, the first job's start) is known once every drive has reported.
  const auto until = std::chrono::steady_clock::now() + options_.first_position_timeout;
  while (!master_->heard_all() && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  if (!master_->heard_all()) {
    loop_->stop();
    throw std::runtime_error(fmt::format("the drives sent no position (TPDO1) within {} ms of the loop's start",
                                         options_.first_position_timeout.count()));
  }
  // One more cycle for the follower to publish the joints.
  std::this_thread::sleep_for(std::chrono::nanoseconds(std::int64_t(3e9 / bus_config_.cycle_hz)));
  if (!bus_config_.enable_at_start) {
    spdlog::info("real-time loop at {} Hz; drives disabled until `enable` or `start`", bus_config_.cycle_hz);
    return;
  }
  if (ExecutorResult enabled = enable(); !enabled.ok) {
    loop_->stop();
    throw std::runtime_error(enabled.message);
  }
  spdlog::info("drives enabled at start-up ([bus] enable_at_start); real-time loop at {} Hz", bus_config_.cycle_hz);
}

ExecutorResult MotionJobExecutor::enable() {
  if (!fault_.empty()) return ExecutorResult::failure("fault: " + fault_ + ": reset first");
  if (follower_->report().enabled) return ExecutorResult::success();
  master_->request_enable();
  if (!wait_enabled(options_.enable_timeout)) {
    const std::string why = master_->has_fault() ? hal::describe(master_->fault()) : "no fault reported";
    master_->request_disable();
    return ExecutorResult::failure(fmt::format("the drives did not reach Operation enabled within {} ms ({})",
                                               options_.enable_timeout.count(), why));
  }
  spdlog::info("drives enabled, holding where they stand");
  return ExecutorResult::success();
}

ExecutorResult MotionJobExecutor::disable() {
  if (moving()) return ExecutorResult::failure("a job is moving: abort it first");
  master_->request_disable();
  spdlog::info("drives disabled");
  return ExecutorResult::success();
}

MotionJobExecutor::~MotionJobExecutor() { shutdown(); }

bool MotionJobExecutor::wait_enabled(std::chrono::milliseconds timeout) const {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < until) {
    if (master_->enabled() && !master_->has_fault() && follower_->report().enabled) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

Eigen::Vector3d MotionJobExecutor::machine_position() const {
  const Eigen::Vector3d p = machine_.kinematics.kinematics->forward(joint_position()).translation();
  const Eigen::Vector3d start = interp::start_position(machine_.interpreter);
  return (p - start).norm() < at_start_mm ? start : p;
}

kinematics::JointVector MotionJobExecutor::joint_position() const {
  const kinematics::Kinematics& k = *machine_.kinematics.kinematics;
  const SetpointFollower::Report r = follower_->report();
  kinematics::JointVector q(k.joint_count());
  for (int j = 0; j < k.joint_count(); ++j) q[j] = kinematics::from_user_units(k.joints()[std::size_t(j)], r.joints[std::size_t(j)]);
  return q;
}

bool MotionJobExecutor::moving() const {
  if (!job_) return false;
  const auto phase = follower_->phase();
  return phase == SetpointFollower::Phase::waiting || phase == SetpointFollower::Phase::following;
}

void MotionJobExecutor::drop_job() {
  follower_->cancel();
  // Nothing commands the spindle and the outputs any more: off, as a job that ended leaves them.
  if (job_) master_->request_auxiliary_stop();
  job_.reset();
}

ExecutorResult MotionJobExecutor::load(const ProgramText& program) {
  if (!moving()) drop_job();
  DryRun plan = dry_run(program, machine_, machine_position(), joint_position());
  if (!plan.ok()) return ExecutorResult::failure(plan.error);
  spdlog::info("program '{}': {} blocks, {} moves, {:.3f} mm in {:.3f} s ({} cycles), reachable", program.name,
               plan.blocks, plan.moves, plan.length_mm, plan.duration_s, plan.cycles);
  loaded_ = Loaded{program, plan};
  return ExecutorResult::success();
}

ExecutorResult MotionJobExecutor::start() {
  if (!loaded_) return ExecutorResult::failure("no program is loaded");
  if (!fault_.empty()) return ExecutorResult::failure("fault: " + fault_);
  if (moving()) return ExecutorResult::failure("the last job is still coming to a stop");
  if (ExecutorResult enabled = enable(); !enabled.ok) return enabled;
  drop_job();
  const auto lead = follower_->queue().capacity() / 4;
  ++job_id_;
  follower_->begin(job_id_);
  SetpointFollower* follower = follower_.get();
  JobPlanner::Options options{job_id_, lead, feed_override_, joint_position(), follower, fault_hook_};
  options.spindle_override = spindle_override_;
  options.optional_stop = optional_stop_;
  if (bus_config_.spindle) {
    hal::CanOpenMaster* master = master_.get();
    options.spindle_actual_rpm = [master] { return master->auxiliary_report().spindle_actual_rpm; };
  }
  job_ = std::make_unique<JobPlanner>(loaded_->program, machine_, machine_position(), follower_->queue(), options,
                                      [follower] { follower->primed(); });
  ended_job_stopped_ = false;
  job_length_mm_ = loaded_->plan.length_mm;
  return ExecutorResult::success();
}

ExecutorResult MotionJobExecutor::act(JobPlanner::Action action, double factor) {
  if (!job_ || !moving()) return ExecutorResult::failure("no job is moving");
  const std::string why = job_->act(action, factor);
  return why.empty() ? ExecutorResult::success() : ExecutorResult::failure(why);
}

ExecutorResult MotionJobExecutor::pause() { return act(JobPlanner::Action::hold); }
ExecutorResult MotionJobExecutor::resume() { return act(JobPlanner::Action::resume); }

ExecutorResult MotionJobExecutor::abort() {
  if (!moving()) return ExecutorResult::success();
  return act(JobPlanner::Action::abort);
}

ExecutorResult MotionJobExecutor::set_feed_override(double factor) {
  if (moving()) {
    if (ExecutorResult r = act(JobPlanner::Action::set_override, factor); !r.ok) return r;
  }
  feed_override_ = factor;
  return ExecutorResult::success();
}

ExecutorResult MotionJobExecutor::set_optional_stop(bool on) {
  if (moving()) {
    if (ExecutorResult r = act(JobPlanner::Action::set_optional_stop, on ? 1.0 : 0.0); !r.ok) return r;
  }
  optional_stop_ = on;
  return ExecutorResult::success();
}

ExecutorResult MotionJobExecutor::set_spindle_override(double factor) {
  if (!machine_.spindle) return ExecutorResult::failure("this machine has no spindle ([spindle] in its machine file)");
  if (moving()) {
    if (ExecutorResult r = act(JobPlanner::Action::set_spindle_override, factor); !r.ok) return r;
  }
  spindle_override_ = factor;
  return ExecutorResult::success();
}

ExecutorResult MotionJobExecutor::reset() {
  if (master_->stopping_on_path()) return ExecutorResult::failure("the stop along the path is still running");
  drop_job();
  loaded_.reset();
  std::string restarted;
  if (fault_kind_ == hal::DriveFault::Kind::bus_off) {
    if (bus_spec_.kind != BusSpec::Kind::socketcan)
      return ExecutorResult::failure("bus off on a bus nurbsd cannot restart");
    const hal::CanRestartResult r = hal::restart_can_controller(bus_spec_.interface);
    spdlog::log(r.restarted ? spdlog::level::info : spdlog::level::err, "reset: {}", r.message);
    if (!r.restarted) return ExecutorResult::failure(r.message);
    restarted = r.message;
  }
  // The drives leave Fault and stay disabled: only a new start enables and moves them.
  master_->request_disable();
  master_->request_fault_reset();
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(200) +
                     std::chrono::milliseconds(std::lround(10'000.0 / bus_config_.cycle_hz));
  do {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  } while (std::chrono::steady_clock::now() < until && master_->has_fault());
  if (master_->has_fault())
    return ExecutorResult::failure("the fault is still there: " + hal::describe(master_->fault()));
  fault_.clear();
  fault_kind_ = hal::DriveFault::Kind::none;
  return restarted.empty() ? ExecutorResult::success() : ExecutorResult{true, restarted};
}

std::string MotionJobExecutor::describe_fault(const hal::DriveFault& f) const {
  std::string text = hal::describe(f);
  if (f.kind == hal::DriveFault::Kind::planner_failed && job_ && !job_->failure().empty())
    text += ": " + job_->failure();
  if (f.kind == hal::DriveFault::Kind::kinematics_failed) {
    const MotionSetpoint at = follower_->refused();
    text += fmt::format(": line {}: the machine cannot reach ({:.3f}, {:.3f}, {:.3f}) mm: {}", at.line, at.machine[0],
                        at.machine[1], at.machine[2],
                        kinematics::describe(follower_->refusal(), *machine_.kinematics.kinematics));
  }
  const bool on_path = hal::planner_can_stop(f.kind) && master_->stopping_on_path();
  return text + (on_path ? "; stopping the other drives along the path" : "; every drive quick-stopped");
}

void MotionJobExecutor::poll(ExecutorSnapshot& snapshot) {
  const SetpointFollower::Report r = follower_->report();
  const auto phase = follower_->phase();
  if (fault_.empty()) {
    if (master_->has_fault()) {
      const hal::DriveFault f = master_->fault();
      fault_kind_ = f.kind;
      fault_ = describe_fault(f);
    } else if (job_ && phase == SetpointFollower::Phase::failed) {
      const MotionSetpoint at = follower_->refused();
      fault_ = fmt::format("line {}: the machine cannot reach ({:.3f}, {:.3f}, {:.3f}) mm: {}", at.line, at.machine[0],
                           at.machine[1], at.machine[2], kinematics::describe(follower_->refusal(), *machine_.kinematics.kinematics));
      master_->request_quick_stop();
      drop_job();
    } else if (job_ && !job_->failure().empty()) {
      fault_ = "planner: " + job_->failure();
      master_->request_quick_stop();
      drop_job();
    }
  }
  // A stop along the path follows the job's abort to rest; then the job goes.
  if (!fault_.empty() && job_ && !master_->stopping_on_path()) drop_job();
  const bool followed = job_ && phase != SetpointFollower::Phase::waiting;
  snapshot.joints.assign(r.joints.begin(), r.joints.begin() + r.joint_count);
  if (followed) {
    snapshot.position = r.program;
  } else if (r.line == 0) {
    const Eigen::Vector3d p = machine_position() - offset_mm_;
    snapshot.position = {p.x(), p.y(), p.z()};
  }
  snapshot.line = job_ ? r.line : snapshot.line;
  snapshot.progress = followed && job_length_mm_ > 0 ? std::clamp(r.s / job_length_mm_, 0.0, 1.0) : (job_ ? 0.0 : snapshot.progress);
  snapshot.feed_mm_s = moving() ? r.v : 0.0;
  const hal::RealtimeLoop::Stats stats = loop_->stats();
  snapshot.cycles = stats.cycles;
  snapshot.overruns = stats.overruns;
  snapshot.max_cycle_us = double(stats.compute.max_ns()) / 1e3;
  snapshot.finished = job_ && phase == SetpointFollower::Phase::ended;
  snapshot.fault = fault_;
  // A program that ends without M5 and M9 leaves neither the spindle nor the coolant on.
  if (snapshot.finished && !ended_job_stopped_) master_->request_auxiliary_stop(), ended_job_stopped_ = true;
  poll_machine_codes(snapshot);
}

void MotionJobExecutor::poll_machine_codes(ExecutorSnapshot& snapshot) const {
  if (job_) {
    const JobPlanner::CodesStatus codes = job_->codes_status();
    // The planning thread is a lead ahead: the job stands at the stop once the loop follows its setpoints.
    const bool there = follower_->report().at_stop;
    snapshot.stop = there ? codes.stop : std::string{};
    snapshot.stop_needs_resume = there && codes.needs_resume;
    snapshot.mist = codes.io.mist;
    snapshot.flood = codes.io.flood;
    snapshot.outputs = codes.io.outputs;
    snapshot.tool = codes.io.tool;
  } else {
    snapshot.stop.clear();
    snapshot.stop_needs_resume = false;
  }
  const hal::CanOpenMaster::AuxiliaryReport aux = master_->auxiliary_report();
  snapshot.spindle_commanded_rpm = aux.spindle_commanded_rpm;
  snapshot.spindle_actual_rpm = aux.spindle_actual_rpm;
  snapshot.spindle_direction = aux.spindle_commanded_rpm > 0 ? "cw" : aux.spindle_commanded_rpm < 0 ? "ccw" : "off";
  snapshot.spindle_at_speed = machine_.spindle && aux.spindle_commanded_rpm != 0.0 &&
                              machine::spindle_at_speed(aux.spindle_commanded_rpm, aux.spindle_actual_rpm, *machine_.spindle);
  // What the I/O node was last sent: coolant off after a fault or the job's end, whatever the program said.
  if (machine_.io.node != 0) {
    const auto bit = [&](const std::optional<int>& b) { return b && (aux.outputs >> *b) & 1; };
    snapshot.mist = bit(machine_.io.mist);
    snapshot.flood = bit(machine_.io.flood);
  }
  snapshot.spindle_override = spindle_override_;
  snapshot.optional_stop = optional_stop_;
}

void MotionJobExecutor::shutdown() {
  if (shut_down_ || !loop_) return;
  shut_down_ = true;
  // The daemon aborts an active job before; a job left moving is stopped along its path here.
  if (moving()) (void)act(JobPlanner::Action::abort);
  const auto until = std::chrono::steady_clock::now() + options_.stop_timeout;
  while (moving() && !master_->has_fault() && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  if (moving()) {
    spdlog::error("shutdown: motion did not end within {} ms: quick stop", options_.stop_timeout.count());
    master_->request_quick_stop();
  }
  drop_job();
  const hal::RealtimeLoop::Stats s = loop_->stats();
  spdlog::info("real-time loop: {} cycles, {} overruns, {} starved, wake-up p99 {:.0f} us, compute p99 {:.0f} us max {:.0f} us",
               s.cycles, s.overruns, follower_->starved_cycles(), s.wake_latency.quantile_ns(0.99) / 1e3,
               s.compute.quantile_ns(0.99) / 1e3, s.compute.max_ns() / 1e3);
  master_->request_disable();
  // A few cycles for the disable to go out on the bus and be answered.
  std::this_thread::sleep_for(std::chrono::milliseconds(std::lround(20 + 5000.0 / bus_config_.cycle_hz)));
  loop_->stop();
  spdlog::info("drives disabled, real-time loop stopped");
}

ExecutorFactory motion_executor_factory(DriveBusOpener open_bus) {
  return [open_bus = std::move(open_bus)](const DaemonOptions& options, std::string& error) -> std::unique_ptr<JobExecutor> {
    try {
      return std::make_unique<MotionJobExecutor>(options.machine, options.bus, open_bus);
    } catch (const std::exception& e) {
      error = e.what();
      return nullptr;
    }
  };
}

}  // namespace nurbsd::daemon
