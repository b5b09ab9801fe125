#include "tools/nurbsd/SetpointFollower.hpp"

#include <chrono>

namespace nurbsd::daemon {

SetpointFollower::SetpointFollower(const kinematics::MachineKinematics& machine, std::size_t queue_capacity,
                                   hal::AuxiliaryIo* auxiliary)
    : kinematics_(*machine.kinematics), auxiliary_(auxiliary), queue_(queue_capacity) {
  q_ = kinematics::JointVector::Zero(kinematics_.joint_count());
  solved_ = q_;
  fixed_orientation_ = machine.tool_orientation.toRotationMatrix();
}

void SetpointFollower::begin(std::uint32_t job) {
  primed_.store(false, std::memory_order_relaxed);
  abort_.store(abort_none, std::memory_order_relaxed);
  starved_in_a_row_ = 0;
  progress_ns_.store(std::chrono::duration_cast<std::chrono::nanoseconds>(
                         std::chrono::steady_clock::now().time_since_epoch()).count(),
                     std::memory_order_relaxed);
  phase_.store(Phase::waiting, std::memory_order_relaxed);
  job_.store(job, std::memory_order_release);
}

MotionSetpoint SetpointFollower::refused() const {
  (void)phase_.load(std::memory_order_acquire);
  return refused_;
}

kinematics::IkResult SetpointFollower::refusal() const {
  (void)phase_.load(std::memory_order_acquire);
  return refusal_;
}

void SetpointFollower::raise(hal::DriveFault::Kind kind, const hal::CycleContext& context, std::int64_t value,
                             std::int64_t limit) {
  if (faults_) faults_->raise({kind, 0, 0, 0, value, context.cycle, limit});
}

void SetpointFollower::planner_failed() {
  if (faults_) faults_->raise({hal::DriveFault::Kind::planner_failed, 0, 0, 0, 0, 0, 0});
}

void SetpointFollower::update(const hal::CycleContext& context, hal::JointIo& io) noexcept {
  const std::uint32_t job = job_.load(std::memory_order_acquire);
  const auto joints = kinematics_.joints();
  const int n = kinematics_.joint_count();
  if (job != following_job_) {
    // A new job (or a cancel): start from where the drives are commanded now.
    following_job_ = job;
    for (int j = 0; j < n; ++j) q_[j] = kinematics::from_user_units(joints[std::size_t(j)], io.target[std::size_t(j)]);
  }
  MotionSetpoint sp;
  const Phase phase = phase_.load(std::memory_order_relaxed);
  // A fault stop along the path follows the planner's abort to rest; the drives still enabled go with it.
  const bool on_path = io.stopping_on_path && phase == Phase::following;
  if (on_path && abort_.load(std::memory_order_relaxed) == abort_none) abort_.store(abort_asked, std::memory_order_release);
  if (on_path && abort_.load(std::memory_order_acquire) == abort_refused) io.path_stopped = true;
  const bool may_follow = job != 0 && ((io.enabled && !io.faulted) || on_path) &&
                          (phase == Phase::following || (phase == Phase::waiting && primed_.load(std::memory_order_acquire)));
  io.path_stop_possible = job != 0 && phase == Phase::following && !io.faulted;
  if (job != 0 && phase == Phase::following && !io.faulted && deadline_ns_ > 0) {
    const std::int64_t since = context.wake_time_ns - progress_ns_.load(std::memory_order_acquire);
    if (since > deadline_ns_) {
      raise(hal::DriveFault::Kind::planner_deadline, context, since, deadline_ns_);
      io.path_stop_possible = false;
    }
  }
  if (!may_follow) {
    // Setpoints of an old job are dropped here, on the consumer side: the queue has one consumer.
    while (job == 0 && queue_.pop(sp)) {
    }
    publish(io);
    return;
  }
  bool got = false;
  while (queue_.pop(sp)) {
    if (sp.job == job) {
      got = true;
      break;
    }
  }
  if (!got) {
    if (phase == Phase::following) {
      starved_.fetch_add(1, std::memory_order_relaxed);
      if (on_path) {
        io.path_stopped = true;  // the planner gives no more: the master quick-stops what still moves
      } else if (++starved_in_a_row_ > starved_limit_) {
        io.path_stop_possible = false;
        raise(hal::DriveFault::Kind::setpoints_starved, context, starved_in_a_row_, starved_limit_);
      }
    }
    publish(io);
    return;
  }
  starved_in_a_row_ = 0;
  pose_.translation() = Eigen::Vector3d(sp.machine[0], sp.machine[1], sp.machine[2]);
  pose_.linear() = sp.has_orientation ? Eigen::Quaterniond(sp.orientation[0], sp.orientation[1], sp.orientation[2],
                                                           sp.orientation[3]).toRotationMatrix()
                                      : fixed_orientation_;
  for (int j = 0; j < sp.joint_count && j < n; ++j) solved_[j] = sp.joints[std::size_t(j)];
  if (const kinematics::IkResult r = sp.joint_count == n ? kinematics::IkResult{} : kinematics_.inverse(pose_, q_, solved_); !r) {
    refused_ = sp;
    refusal_ = r;
    phase_.store(Phase::failed, std::memory_order_release);
    io.path_stop_possible = false;
    raise(hal::DriveFault::Kind::kinematics_failed, context, sp.line);
    publish(io);
    return;
  }
  q_ = solved_;
  if (auxiliary_) {
    auxiliary_->spindle_rpm = sp.spindle_rpm;
    auxiliary_->outputs = sp.outputs;
  }
  for (int j = 0; j < n; ++j) io.target[std::size_t(j)] = kinematics::to_user_units(joints[std::size_t(j)], q_[j]);
  for (int k = 0; k < 3; ++k) program_[std::size_t(k)].store(sp.program[std::size_t(k)], std::memory_order_relaxed);
  s_.store(sp.s, std::memory_order_relaxed);
  v_.store(sp.v, std::memory_order_relaxed);
  line_.store(sp.line, std::memory_order_relaxed);
  at_stop_.store(sp.at_stop, std::memory_order_relaxed);
  phase_.store(sp.last ? Phase::ended : Phase::following, std::memory_order_release);
  if (sp.last && on_path) io.path_stopped = true;
  publish(io);
}

void SetpointFollower::publish(const hal::JointIo& io) {
  const bool enabled = io.enabled && !io.faulted;
  const auto values = enabled ? std::span<const double>(io.target) : io.actual;
  for (std::size_t j = 0; j < values.size() && j < joints_.size(); ++j)
    joints_[j].store(values[j], std::memory_order_relaxed);
  enabled_.store(enabled, std::memory_order_relaxed);
}

SetpointFollower::Report SetpointFollower::report() const {
  Report r;
  for (std::size_t k = 0; k < 3; ++k) r.program[k] = program_[k].load(std::memory_order_relaxed);
  r.joint_count = kinematics_.joint_count();
  for (int j = 0; j < r.joint_count; ++j) r.joints[std::size_t(j)] = joints_[std::size_t(j)].load(std::memory_order_relaxed);
  r.s = s_.load(std::memory_order_relaxed);
  r.v = v_.load(std::memory_order_relaxed);
  r.line = line_.load(std::memory_order_relaxed);
  r.at_stop = at_stop_.load(std::memory_order_relaxed);
  r.enabled = enabled_.load(std::memory_order_relaxed);
  return r;
}

}  // namespace nurbsd::daemon
