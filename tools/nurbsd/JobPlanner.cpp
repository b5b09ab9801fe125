#include "tools/nurbsd/JobPlanner.hpp"

#include <chrono>
#include <stdexcept>

#include <fmt/format.h>

#include "tools/machine-file/MachinePlannerOptions.hpp"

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
      source_(text_, program.name, {&machine.interpreter, &machine.kinematics, machine.limits, options.start_joints},
              start_machine),
      codes_(stops_, {options.optional_stop, false}),
      spindle_override_(options.spindle_override),
      fitter_(source_, machine.fit),
      planner_(fitter_, machine::planner_options(machine)),
      interpolator_(machine.limits.cycle_s, start_machine),
      queue_(queue),
      options_(options),
      primed_(std::move(primed)) {
  machine::set_tool_orientation(source_, machine);
  source_.keep_stops(stops_);
  if (options_.lead_cycles < 1 || options_.lead_cycles >= queue.capacity())
    throw std::invalid_argument("job planner: the lead must be shorter than the queue");
  if (options_.feed_override != 1.0) planner_.set_override(options_.feed_override, 0.0);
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
  // The interpolator's time: everything up to it is queued and cannot change.
  const double now = interpolator_.time();
  bool ok = false;
  switch (r.action) {
    case Action::hold: ok = planner_.hold(now); break;
    // At a program stop the resume is the operator's; else a feed hold's.
    case Action::resume: ok = codes_.resume(planner_, now) || planner_.resume(now); break;
    case Action::abort:
      codes_.stop_machine();
      ok = planner_.abort(now);
      break;
    case Action::set_override: ok = planner_.set_override(r.factor, now); break;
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

bool JobPlanner::produce() {
  if (!unsent_) {
    planner_.keep_from(interpolator_.time());
    planner_.plan_until(interpolator_.time() + interpolator_.cycle());
    const bool complete = planner_.finished() || planner_.standing();
    planner::PathSetpoint sp;
    if (!interpolator_.step(planner_.segments(), planner_.pieces(), complete, sp))
      throw std::logic_error(fmt::format("the planner did not reach t = {:.4f} s", interpolator_.time()));
    planner_.release(interpolator_.segments_passed(), interpolator_.pieces_passed());
    interpolator_.forget(interpolator_.segments_passed(), interpolator_.pieces_passed());
    codes_.advance(planner_, interpolator_.time());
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
    m.last = sp.last && planner_.finished();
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
    codes_.spindle_ready(planner_, interpolator_.time());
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
      std::unique_lock lock(mutex_);
      changed_.wait_for(lock, idle_wait, [&] { return request_.has_value() || stop.stop_requested(); });
    }
    std::lock_guard lock(mutex_);
    complete_ = pushed_last_;
  } catch (const std::exception& e) {
    std::lock_guard lock(mutex_);
    failure_ = e.what();
  }
  changed_.notify_all();
}

}  // namespace nurbsd::daemon
