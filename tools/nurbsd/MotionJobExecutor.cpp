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
#include "tools/nurbsd/JogProgram.hpp"
#include "tools/nurbsd/KrlRunFromLine.hpp"
#include "tools/nurbsd/RunFromLine.hpp"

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
      mdi_(machine_.kind == "serial_6r"),
      bus_spec_(bus),
      fault_hook_(PlannerFaultHook::from_environment()) {
  check_joints_match(machine_, bus_config_);
  if (fault_hook_.kind != PlannerFaultHook::Kind::none)
    spdlog::warn("TEST HOOK NURBSD_TEST_PLANNER_FAULT: {}; never set it on a machine", fault_hook_.describe());
  const Eigen::Vector3d start = interp::start_position(machine_.interpreter);
  offset_mm_ = start - machine_.interpreter.start_mm;
  if (!machine_.kept_parameters)
    spdlog::info("{}: no [interpreter].parameter_file: offsets and homes set by programs (G10, G92, G28.1) are not "
                 "kept from job to job", machine_.path.string());
  else if (const std::string why = parameter_refusal(); !why.empty())
    spdlog::error("{}; jobs are refused until it is fixed or removed", why);
  else
    spdlog::info("offsets and homes kept in {} ({} parameters read)", machine_.kept_parameters->file().string(),
                 machine_.kept_parameters->values().size());
  if (!machine_.kept_tools)
    spdlog::info("{}: no [interpreter].tool_table_file: tool table changes by programs (G10 L1, L10, L11) hold for "
                 "their job only; every job starts from [[tools]]", machine_.path.string());
  else if (const std::string error = machine_.kept_tools->error(); !error.empty())
    spdlog::error("the tool table file is damaged: {}; jobs are refused until it is fixed or removed", error);
  else if (machine_.kept_tools->read_from_file())
    spdlog::info("tool table kept in {} ({} tools read; the machine file's [[tools]] are not used while it exists)",
                 machine_.kept_tools->file().string(), machine_.kept_tools->tools().tools().size());
  else
    spdlog::info("tool table kept in {} (not there yet: the machine file's [[tools]] until a program changes a tool)",
                 machine_.kept_tools->file().string());
  DriveBus opened = open_bus(machine_, bus);
  drives_ = std::move(opened.drives);
  bus_ = std::move(opened.bus);
  spdlog::info("bringing up {} drive(s) on {}", bus_config_.drives.size(), bus_->name());
  const hal::BroughtUp up = hal::bring_up_drives(*bus_, bus_config_);
  master_ = std::make_unique<hal::CanOpenMaster>(*bus_, up.config);
  master_->seed_heartbeats(up.heartbeats);
  master_->set_joint_groups(coupled_joint_groups(*machine_.kinematics.kinematics));
  const auto lead = std::max<std::size_t>(8, std::size_t(std::lround(bus_config_.planner_lead_ms / 1000.0 * bus_config_.cycle_hz)));
  follower_ = std::make_unique<SetpointFollower>(machine_.kinematics, 4 * lead, &master_->auxiliary());
  optional_stop_ = machine_.optional_stop;
  follower_->report_faults_to(&master_->faults());
  // The planner runs `lead` cycles ahead: a planning thread silent for as long has let the queue run dry.
  follower_->set_planner_deadline(std::int64_t(double(lead) / bus_config_.cycle_hz * 1e9), 0);
  loop_ = std::make_unique<hal::RealtimeLoop>(*master_, *follower_, hal::RealtimeLoop::Options{.hz = bus_config_.cycle_hz});
  homing_ = std::make_unique<MachineHoming>(machine_, *master_);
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
  if (job_) {
    job_->stop();
    keep_parameters();
  }
  job_.reset();
  jog_.reset();
  after_approach_.reset();
}

std::string MotionJobExecutor::parameter_refusal() const {
  if (machine_.kept_parameters)
    if (const std::string error = machine_.kept_parameters->error(); !error.empty())
      return "the parameter file is damaged, so no job runs from it: " + error;
  if (machine_.kept_tools)
    if (const std::string error = machine_.kept_tools->error(); !error.empty())
      return "the tool table file is damaged, so no job runs from it: " + error;
  return "";
}

void MotionJobExecutor::keep_parameters() {
  if (!job_ || kept_job_ == job_id_) return;
  const std::optional<std::map<int, double>> parameters = job_->persistent_parameters();
  if (!parameters) return;  // still planning
  kept_job_ = job_id_;
  if (const std::optional<interp::ToolTable> tools = job_->tool_table()) keep_tools(*tools);
  if (!machine_.kept_parameters || *parameters == machine_.kept_parameters->values()) return;
  try {
    machine_.kept_parameters->replace(*parameters);
    ++kept_version_;
  } catch (const std::exception& e) {
    spdlog::error("the job's offsets and homes are not kept: {}", e.what());
  }
}

void MotionJobExecutor::keep_tools(const interp::ToolTable& tools) {
  const interp::ToolTable before = machine_.kept_tools ? machine_.kept_tools->tools() : machine_.interpreter.tools;
  const std::vector<std::string> changes = machine::tool_changes(before, tools);
  if (changes.empty()) return;
  std::string kept;
  if (!machine_.kept_tools) {
    kept = "not kept: the machine has no [interpreter].tool_table_file, the next job starts from [[tools]] again";
  } else {
    try {
      machine_.kept_tools->replace(tools);
      ++kept_version_;
      kept = "kept in " + machine_.kept_tools->file().string();
    } catch (const std::exception& e) {
      kept = std::string("not kept: ") + e.what();
    }
  }
  for (const std::string& change : changes) spdlog::info("program '{}' changed {}; {}", running_.name, change, kept);
}

ExecutorResult MotionJobExecutor::load(const ProgramText& program) {
  if (!moving()) drop_job();
  if (const std::string why = parameter_refusal(); !why.empty()) return ExecutorResult::failure(why);
  DryRun plan = dry_run(program, machine_, machine_position(), joint_position());
  if (!plan.ok()) return ExecutorResult::failure(plan.error);
  spdlog::info("program '{}': {} blocks, {} moves, {:.3f} mm in {:.3f} s ({} cycles), reachable", program.name,
               plan.blocks, plan.moves, plan.length_mm, plan.duration_s, plan.cycles);
  loaded_ = Loaded{program, plan, machine_position(), {}, kept_version_};
  return ExecutorResult::success();
}

ExecutorResult MotionJobExecutor::start() {
  if (!loaded_) return ExecutorResult::failure("no program is loaded");
  if (const std::string why = homing_->refusal(); !why.empty()) return ExecutorResult::failure(why);
  if ((machine_position() - loaded_->at).norm() > at_start_mm || loaded_->kept_version != kept_version_) {
    // Jogged or moved by MDI since LOAD (or its offsets changed): the program starts from here, so it is validated from here.
    DryRun plan = dry_run(loaded_->program, machine_, machine_position(), joint_position());
    if (!plan.ok()) return ExecutorResult::failure("from where the machine stands now: " + plan.error);
    loaded_->plan = plan;
    loaded_->at = machine_position();
    loaded_->kept_version = kept_version_;
  }
  return run_job(loaded_->program, loaded_->plan);
}

ExecutorResult MotionJobExecutor::start_at(int line, bool check) {
  if (!loaded_) return ExecutorResult::failure("no program is loaded");
  if (const std::string why = homing_->refusal(); !why.empty()) return ExecutorResult::failure(why);
  const ProgramText& program = loaded_->program;
  const bool krl = interp::program_kind(program.name) == interp::ProgramKind::krl;
  if (krl)
    if (const std::string why = krl_line_refusal(program, line); !why.empty()) return ExecutorResult::failure(why);
  // G-code: the lines before are taken as run from the machine's program start ([path].start_mm),
  // where a full run of the program starts after power-on. A KRL program starts where the robot
  // stands (its first PTP usually goes home): its lines before are taken as run from here.
  const machine::ProgramTrajectory::Start origin =
      krl ? machine::ProgramTrajectory::Start{machine_position(), joint_position()}
          : machine::ProgramTrajectory::Start{interp::start_position(machine_.interpreter), {}};
  RunFromLine r = krl ? RunFromLine{} : run_from_line(program, line, machine_, origin.machine);
  if (!r.ok()) return ExecutorResult::failure(r.error);
  // Where the full run stands when the line starts, and how fast it goes there.
  const DryRun full = dry_run(program, machine_, origin.machine, origin.joints, line);
  if (!full.ok() || !full.probe_point) return ExecutorResult::failure(full.ok() ? "the program ends before that line" : full.error);
  if (krl) r = run_from_krl_line(program, line, machine_, origin, full);
  if (!r.ok()) return ExecutorResult::failure(r.error);
  if (!krl && full.probe_io.tool != 0) restore_tool_change(r, line, full.probe_io.tool);
  // The lines before are not run on the machine: a spindle, coolant or output they leave on would
  // not be on, and a cut would start without its spindle.
  const machine::MachineIo& io = full.probe_io;
  if (io.spindle_direction != 0 || io.mist || io.flood || io.outputs != 0)
    return ExecutorResult::failure(fmt::format(
        "line {}: the lines before it leave the {} on, which a run from a line does not restore: start at a line before "
        "they switch it on, or run the program from its start", line,
        io.spindle_direction != 0 ? "spindle" : io.outputs != 0 ? "digital outputs (M62-M65)" : "coolant"));
  // At rest there: the last sample before the line is within a cycle of the stop (jerk-limited:
  // below j T^2 / 2 mm/s, within j T^3 / 6 mm of the point).
  const double T = machine_.limits.cycle_s, j = machine_.limits.max_jerk_mm_s3;
  const bool at_rest = full.probe_speed_mm_s <= j * T * T && (*full.probe_point - r.point).norm() <= j * T * T * T;
  const DryRun approach = dry_run(r.approach, machine_, machine_position(), joint_position());
  if (!approach.ok())
    return ExecutorResult::failure(fmt::format("the approach to line {} ({}): {}", line, r.approach_summary, approach.error));
  DryRun rest;
  if (!at_rest) {
    rest = dry_run(r.program, machine_, r.point, r.joints);
    if (!rest.ok()) return ExecutorResult::failure(rest.error);
  }
  const std::string how = at_rest ? "the full run's own setpoints from there"
                                  : fmt::format("from rest (the full run passes there at {:.3f} mm/s)", full.probe_speed_mm_s);
  const std::string summary = fmt::format("line {}: approach {} ({:.3f} mm, {:.2f} s), then {}", line, r.approach_summary,
                                          approach.length_mm, approach.duration_s, how);
  if (check) return {true, summary};
  if (ExecutorResult started = run_job(r.approach, approach); !started.ok) return started;
  kept_job_ = job_id_;  // the approach's own G54 and M2 are not the program's: nothing of it is kept
  after_approach_ = at_rest ? AfterApproach{Loaded{program, full, origin.machine, origin.joints, kept_version_}, line}
                            : AfterApproach{Loaded{r.program, rest, r.point, r.joints, kept_version_}, 0};
  spdlog::info("start at {}", summary);
  return {true, summary};
}

ExecutorResult MotionJobExecutor::run_job(const ProgramText& program, const DryRun& plan, std::int32_t first_line,
                                         std::optional<machine::ProgramTrajectory::Start> start) {
  if (!fault_.empty()) return ExecutorResult::failure("fault: " + fault_);
  if (moving()) return ExecutorResult::failure("the last motion is still coming to a stop");
  if (homing_->running()) return ExecutorResult::failure("homing is running");
  if (const std::string why = parameter_refusal(); !why.empty()) return ExecutorResult::failure(why);
  if (ExecutorResult enabled = enable(); !enabled.ok) return enabled;
  drop_job();
  running_ = program;
  const auto lead = follower_->queue().capacity() / 4;
  ++job_id_;
  follower_->begin(job_id_);
  SetpointFollower* follower = follower_.get();
  const bool from_start = !start.has_value();
  JobPlanner::Options options{job_id_, lead, feed_override_, from_start ? std::optional(joint_position()) : start->joints,
                              follower, fault_hook_, first_line};
  options.spindle_override = spindle_override_;
  options.optional_stop = optional_stop_;
  if (bus_config_.spindle) {
    hal::CanOpenMaster* master = master_.get();
    options.spindle_actual_rpm = [master] { return master->auxiliary_report().spindle_actual_rpm; };
  }
  job_ = std::make_unique<JobPlanner>(running_, machine_, from_start ? machine_position() : start->machine, follower_->queue(), options,
                                      [follower] { follower->primed(); });
  ended_job_stopped_ = false;
  job_length_mm_ = plan.length_mm;
  return ExecutorResult::success();
}

ExecutorResult MotionJobExecutor::emergency_stop() {
  // The stop first (the next cycle acts on it), then the job: nothing waits for the planner before.
  master_->request_emergency_stop();
  homing_->cancel();
  jog_.reset();
  drop_job();
  if (fault_.empty()) {
    fault_ = "e-stop";
    fault_kind_ = hal::DriveFault::Kind::emergency_stop;
  }
  spdlog::warn("e-stop: every drive to quick stop");
  return ExecutorResult::success();
}

ExecutorResult MotionJobExecutor::jog(const std::string& argument) {
  const JogParse parsed = parse_jog(argument);
  if (!parsed.command) return ExecutorResult::failure(parsed.error);
  const JogCommand& command = *parsed.command;
  const auto now = std::chrono::steady_clock::now();
  if (jog_ && moving()) {
    if (jog_->command.text == command.text && command.continuous() && !jog_->stopping) {
      jog_->alive_until = now + JogCommand::keep_alive;
      return ExecutorResult::success();
    }
    return ExecutorResult::failure(jog_->stopping ? "the jog is stopping: its keep-alive came too late"
                                                  : "another jog is moving: let it stop first");
  }
  if (!fault_.empty()) return ExecutorResult::failure("fault: " + fault_);
  if (moving()) return ExecutorResult::failure("the last motion is still coming to a stop");
  const kinematics::JointVector q = joint_position();
  JogProgram jog = jog_program(command, machine_, q);
  if (!jog.ok()) return ExecutorResult::failure(jog.error);
  DryRun plan;
  if (jog.cartesian_robot && command.continuous()) {
    // As far as the robot can go along the line or the turn (reach, travel, soft limits,
    // singularities), to 1 mm or 1 deg.
    const double speed = std::abs(command.speed);
    auto try_length = [&](double length) {
      ProgramText p = jog.turn ? robot_turn_program(machine_, q, jog.direction, length, speed, jog.turn_accel_deg_s2)
                               : robot_line_program(machine_, q, jog.direction, length, speed);
      DryRun d = dry_run(p, machine_, machine_position(), q);
      if (d.ok()) jog.program = std::move(p);
      return d;
    };
    double good = 0.0, bad = jog.turn ? max_jog_turn_deg : 1000.0;
    DryRun far = try_length(bad);
    if (far.ok()) {
      plan = far;
    } else {
      while (bad - good > 1.0) {
        const double mid = 0.5 * (good + bad);
        if (DryRun d = try_length(mid); d.ok()) {
          good = mid;
          plan = d;
        } else {
          bad = mid;
        }
      }
      if (good == 0.0) return ExecutorResult::failure("jog " + argument + ": the robot cannot move that way: " + far.error);
    }
  } else {
    plan = dry_run(jog.program, machine_, machine_position(), q);
    if (!plan.ok()) return ExecutorResult::failure("jog " + argument + ": " + plan.error);
  }
  if (ExecutorResult r = run_job(jog.program, plan); !r.ok) return r;
  kept_job_ = job_id_;  // the jog's own G54 and M2 are not the operator's: nothing of it is kept
  // The keep-alive counts from the start of the motion, not from the command (finding a robot's reach takes a while).
  jog_ = Jog{command, std::chrono::steady_clock::now() + JogCommand::keep_alive, false};
  spdlog::info("jog '{}': {:.3f} {} planned", argument, plan.length_mm, "mm of path");
  return ExecutorResult::success();
}

ExecutorResult MotionJobExecutor::mdi(const std::string& lines) {
  if (!fault_.empty()) return ExecutorResult::failure("fault: " + fault_);
  if (const std::string why = homing_->refusal(); !why.empty()) return ExecutorResult::failure(why);
  if (moving()) return ExecutorResult::failure("the last motion is still coming to a stop");
  const MdiSession::Program m = mdi_.program(lines);
  if (!m.error.empty()) return ExecutorResult::failure(m.error);
  const DryRun plan = dry_run(m.program, machine_, machine_position(), joint_position());
  if (!plan.ok()) return ExecutorResult::failure(mdi_.locate(plan.error));
  // An MDI command is a job of its own whose end switches the spindle and outputs off, and it has
  // no paused state to resume from a stop: these codes belong in a program.
  if (plan.commands_machine)
    return ExecutorResult::failure("mdi: spindle, coolant, output, tool change and program stop codes (S M3 M4 M5 M6 "
                                   "M7 M8 M9 M62-M65 M0 M1 M60) are not run by MDI: put them in a program");
  if (ExecutorResult r = run_job(m.program, plan); !r.ok) return r;
  mdi_.accept(lines);
  return ExecutorResult::success();
}

ExecutorResult MotionJobExecutor::home(const std::string& axes) {
  if (!fault_.empty()) return ExecutorResult::failure("fault: " + fault_);
  if (moving()) return ExecutorResult::failure("the last motion is still coming to a stop");
  if (homing_->running()) return ExecutorResult::failure("homing is running already");
  // The drives home in Operation enabled, the loop holding the others where they stand.
  if (ExecutorResult enabled = enable(); !enabled.ok) return enabled;
  drop_job();
  return homing_->begin(axes);
}

void MotionJobExecutor::watch_dead_man() {
  if (!jog_ || !jog_->command.continuous() || jog_->stopping || !moving()) return;
  if (std::chrono::steady_clock::now() <= jog_->alive_until) return;
  jog_->stopping = true;
  // Planned to its end already (close to the soft limit) it stops there on its ramp anyway.
  if (const ExecutorResult r = act(JobPlanner::Action::abort); !r.ok) spdlog::info("jog: dead-man released: {}", r.message);
  else spdlog::info("jog: dead-man released: stopping on the ramp");
}

ExecutorResult MotionJobExecutor::act(JobPlanner::Action action, double factor) {
  if (!job_ || !moving()) return ExecutorResult::failure("no job is moving");
  const std::string why = job_->act(action, factor);
  return why.empty() ? ExecutorResult::success() : ExecutorResult::failure(why);
}

ExecutorResult MotionJobExecutor::pause() { return act(JobPlanner::Action::hold); }
ExecutorResult MotionJobExecutor::resume() { return act(JobPlanner::Action::resume); }

ExecutorResult MotionJobExecutor::abort() {
  homing_->stop();  // a drive's homing stops on its own ramp; the drives are back in CSP after it
  if (!moving()) return ExecutorResult::success();
  if (jog_) jog_->stopping = true;
  after_approach_.reset();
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
  homing_->stop();  // an e-stopped homing puts its drives back in CSP first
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
  watch_dead_man();
  if (after_approach_ && job_ && follower_->phase() == SetpointFollower::Phase::ended && fault_.empty()) {
    // The approach is at the line's start, at rest: the program from its line on.
    const AfterApproach next = std::move(*after_approach_);
    after_approach_.reset();
    const ExecutorResult r =
        next.first_line > 0
            ? run_job(next.program.program, next.program.plan, next.first_line,
                      machine::ProgramTrajectory::Start{next.program.at, next.program.joints})
            : run_job(next.program.program, next.program.plan);
    if (!r.ok) fault_ = "start at a line: " + r.message;
  }
  keep_parameters();  // once the job's planning has ended: a kill after it keeps what it set
  const SetpointFollower::Report r = follower_->report();
  const auto phase = follower_->phase();
  if (fault_.empty()) {
    // The planner thread records its failure and then latches it: seen in between, it is the same fault.
    if (job_ && !master_->has_fault() && !job_->failure().empty()) follower_->planner_failed();
    if (master_->has_fault()) {
      const hal::DriveFault f = master_->fault();
      fault_kind_ = f.kind;
      fault_ = f.kind == hal::DriveFault::Kind::emergency_stop ? "e-stop" : describe_fault(f);
    } else if (job_ && phase == SetpointFollower::Phase::failed) {
      const MotionSetpoint at = follower_->refused();
      fault_ = fmt::format("line {}: the machine cannot reach ({:.3f}, {:.3f}, {:.3f}) mm: {}", at.line, at.machine[0],
                           at.machine[1], at.machine[2], kinematics::describe(follower_->refusal(), *machine_.kinematics.kinematics));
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
  } else if (r.line == 0 || !job_) {  // at rest without a job (after a reset, an e-stop): where the drives stand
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
  if (const std::optional<std::string> homed = homing_->take_result()) {
    if (homed->empty()) {
      snapshot.finished = true;
    } else if (fault_.empty()) {
      fault_ = "homing: " + *homed;
      master_->request_quick_stop();
    }
  }
  snapshot.homed = homing_->homed_names();
  snapshot.not_homed = homing_->not_homed_names();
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
  homing_->stop();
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
