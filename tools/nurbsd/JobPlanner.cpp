#include "tools/nurbsd/JobPlanner.hpp"

#include <chrono>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>


namespace nurbsd::daemon {

namespace {

// How long the planning thread sleeps once the lead is queued; well under the lead.
constexpr auto idle_wait = std::chrono::milliseconds(1);
// A command waits this long for the planning thread's answer (a re-plan takes a few ms).
constexpr auto answer_wait = std::chrono::milliseconds(500);

}  // namespace

JobPlanner::JobPlanner(const ProgramText& program, const machine::MachineFile& machine,
                       const Eigen::Vector3d& start_machine, hal::SpscQueue<MotionSetpoint>& queue, Options options,
                       std::function<void()> primed)
    : machine_(machine),
      text_(program.text),
      motion_(text_, program.name, machine, {start_machine, options.start_joints, program.krl_first_line}),
      codes_(motion_.stops(), {options.optional_stop, false}),
      spindle_override_(options.spindle_override),
      queue_(queue),
      options_(options),
      primed_(std::move(primed)) {
  if (options_.lead_cycles < 1 || options_.lead_cycles >= queue.capacity())
    throw std::invalid_argument("job planner: the lead must be shorter than the queue");
  if (options_.feed_override != 1.0) motion_.trajectory().set_override(options_.feed_override);
  thread_ = std::jthread([this](std::stop_token stop) { run(stop); });
}

JobPlanner::~JobPlanner() {
  thread_.request_stop();
  changed_.notify_all();
}

std::string JobPlanner::act(Action action, double factor) {
  std::unique_lock lock(mutex_);
  if (!failure_.empty()) return "the planner failed: " + failure_;
  if (complete_) return "the job's motion is already planned to its end";
  const std::uint64_t id = ++next_id_;
  request_ = Request{action, factor, id};
  if (!changed_.wait_for(lock, answer_wait, [&] { return answered_id_ >= id || !failure_.empty() || complete_; }))
    return "the planning thread did not answer in time";
  if (answered_id_ < id) return complete_ ? "the job's motion is already planned to its end" : "the planner failed";
  return answer_;
}

std::string JobPlanner::failure() const {
  std::lock_guard lock(mutex_);
  return failure_;
}

bool JobPlanner::complete() const {
  std::lock_guard lock(mutex_);
  return complete_;
}

void JobPlanner::apply(const Request& r) {
  // At the interpolator's time: everything up to it is queued and cannot change.
  planner::Trajectory& trajectory = motion_.trajectory();
  bool ok = false;
  switch (r.action) {
    case Action::hold: ok = trajectory.hold(); break;
    // At a program stop the resume is the operator's; else a feed hold's.
    case Action::resume: ok = codes_.resume(trajectory.planner(), trajectory.time()) || trajectory.resume(); break;
    case Action::abort:
      codes_.abort();
      ok = trajectory.abort();
      break;
    case Action::set_override: ok = trajectory.set_override(r.factor); break;
    case Action::set_spindle_override:
      spindle_override_ = r.factor;
      ok = true;
      break;
    case Action::set_optional_stop:
      codes_.set_optional_stop(r.factor != 0.0);
      ok = true;
      break;
  }
  published_waits_ = ~0ull;  // the status says what the action changed before the command's answer
  publish_codes();
  std::lock_guard lock(mutex_);
  answered_id_ = r.id;
  answer_ = ok ? "" : "the lookahead found no plan that keeps the limits from here (the old plan stands)";
}

std::int64_t JobPlanner::now_ns() const {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

void JobPlanner::answer_watch() {
  SetpointFollower* f = options_.follower;
  if (!f) return;
  f->planner_progress(now_ns());
  if (f->abort_wanted()) {
    codes_.abort();
    f->abort_answered(motion_.trajectory().abort());
  }
}

bool JobPlanner::produce() {
  answer_watch();
  if (!unsent_ && options_.fault_hook.due(plan_time())) {
    if (options_.fault_hook.kind == PlannerFaultHook::Kind::hang) {
      while (!stop_.stop_requested()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
      return false;
    }
    if (options_.fault_hook.kind == PlannerFaultHook::Kind::throw_error)
      throw std::runtime_error(fmt::format("injected planner failure at t = {:.3f} s (NURBSD_TEST_PLANNER_FAULT)",
                                           plan_time()));
  }
  if (!unsent_) {
    planner::PathSetpoint sp;
    if (!motion_.next(sp)) throw std::logic_error("the job's motion ended before its last setpoint was queued");
    codes_.advance(motion_.trajectory().planner(), plan_time());
    if (sp.line < options_.first_line) {
      // Planned through, not sent: nothing stands at a stop there (run from a line refuses one
      // that starts with the spindle running, so no cut after it misses its wait).
      codes_.resume(motion_.trajectory().planner(), plan_time());
      codes_.spindle_ready(motion_.trajectory().planner(), plan_time());
    }
    check_spindle();
    publish_codes();
    MotionSetpoint m;
    m.job = options_.job;
    m.spindle_rpm = codes_.io().commanded_rpm() * spindle_override_;
    m.outputs = machine::output_byte(codes_.io(), machine_.io);
    m.at_stop = codes_.waiting().has_value();
    for (int k = 0; k < 3; ++k) m.machine[std::size_t(k)] = sp.machine[k], m.program[std::size_t(k)] = sp.program[k];
    if (sp.orientation) {
      const Eigen::Quaterniond& o = *sp.orientation;
      m.orientation = {o.w(), o.x(), o.y(), o.z()};
      m.has_orientation = true;
    }
    m.s = sp.path.s;
    m.v = sp.path.v;
    m.line = sp.line;
    if (sp.joint_move) {
      // A joint move runs on its joints; its pose (for status) is their forward kinematics.
      const kinematics::Kinematics& k = *machine_.kinematics.kinematics;
      kinematics::JointVector q;
      sp.joint_move->at(sp.fraction, q);
      m.joint_count = static_cast<std::int32_t>(q.size());
      for (Eigen::Index j = 0; j < q.size(); ++j) m.joints[std::size_t(j)] = q[j];
      const Eigen::Vector3d p = k.forward(q).translation();
      for (int c = 0; c < 3; ++c) m.machine[std::size_t(c)] = p[c], m.program[std::size_t(c)] = p[c] - (sp.machine[c] - sp.program[c]);
    }
    m.last = sp.last;  // an operator stop's rest is no end (Trajectory::next)
    if (m.line < options_.first_line && !m.last) return true;  // planned through, not sent
    options_.first_line = 0;
    if (options_.fault_hook.kind == PlannerFaultHook::Kind::unreachable && options_.fault_hook.due(plan_time()))
      m.machine = {1e9, 1e9, 1e9};  // far outside any machine: the inverse kinematics must refuse it
    unsent_ = m;
  }
  if (!queue_.push(*unsent_)) return false;
  pushed_last_ = unsent_->last;
  unsent_.reset();
  if (++produced_ == options_.lead_cycles || (pushed_last_ && produced_ < options_.lead_cycles)) primed_();
  return true;
}

void JobPlanner::check_spindle() {
  const std::optional<machine::ProgramWait>& wait = codes_.waiting();
  if (!wait || wait->kind != interp::StopWait::spindle_at_speed) return;
  const double commanded = codes_.io().commanded_rpm() * spindle_override_;
  // A program with a cut that waits for the spindle was refused at load on a machine without one.
  if (!options_.spindle_actual_rpm || !machine_.spindle ||
      machine::spindle_at_speed(commanded, options_.spindle_actual_rpm(), *machine_.spindle))
    codes_.spindle_ready(motion_.trajectory().planner(), plan_time());
}

void JobPlanner::publish_codes() {
  const machine::MachineIo& io = codes_.io();
  const bool waiting = codes_.waiting().has_value();
  if (codes_.waits() == published_waits_ && waiting == published_waiting_ && io == published_io_) return;
  CodesStatus s;
  if (const auto& wait = codes_.waiting()) {
    s.stop = wait->reason;
    s.needs_resume = wait->kind != interp::StopWait::spindle_at_speed;
  }
  s.io = io;
  s.spindle_rpm = io.commanded_rpm() * spindle_override_;
  s.optional_stop = codes_.optional_stop();
  published_waits_ = codes_.waits();
  published_waiting_ = waiting;
  published_io_ = io;
  std::lock_guard lock(mutex_);
  codes_status_ = std::move(s);
}

JobPlanner::CodesStatus JobPlanner::codes_status() const {
  std::lock_guard lock(mutex_);
  return codes_status_;
}

void JobPlanner::run(std::stop_token stop) {
  stop_ = stop;
  try {
    while (!stop.stop_requested() && !pushed_last_) {
      std::optional<Request> request;
      {
        std::lock_guard lock(mutex_);
        request.swap(request_);
      }
      if (request) {
        apply(*request);
        changed_.notify_all();
      }
      while (!pushed_last_ && queue_.size() < options_.lead_cycles && produce()) {
      }
      if (pushed_last_) break;
      answer_watch();
      std::unique_lock lock(mutex_);
      changed_.wait_for(lock, idle_wait, [&] { return request_.has_value() || stop.stop_requested(); });
    }
    std::lock_guard lock(mutex_);
    complete_ = pushed_last_;
    if (complete_ && options_.follower) options_.follower->planner_done();
  } catch (const std::exception& e) {
    {
      std::lock_guard lock(mutex_);
      failure_ = e.what();
    }
    if (options_.follower) options_.follower->planner_failed();
  }
  {
    std::lock_guard lock(mutex_);
    kept_ = motion_.source().persistent_parameters();
    kept_tools_ = motion_.source().tool_table();
    ended_ = true;
  }
  changed_.notify_all();
}

void JobPlanner::stop() {
  thread_.request_stop();
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
}

std::optional<std::map<int, double>> JobPlanner::persistent_parameters() const {
  std::lock_guard lock(mutex_);
  return ended_ ? kept_ : std::nullopt;
}

std::optional<interp::ToolTable> JobPlanner::tool_table() const {
  std::lock_guard lock(mutex_);
  return ended_ ? kept_tools_ : std::nullopt;
}

}  // namespace nurbsd::daemon
