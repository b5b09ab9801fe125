#include "tools/nurbsd/SetpointFollower.hpp"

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

void SetpointFollower::update(const hal::CycleContext&, hal::JointIo& io) noexcept {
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
  const bool may_follow = job != 0 && io.enabled && !io.faulted &&
                          (phase == Phase::following || (phase == Phase::waiting && primed_.load(std::memory_order_acquire)));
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
    if (phase == Phase::following) starved_.fetch_add(1, std::memory_order_relaxed);
    publish(io);
    return;
  }
  pose_.translation() = Eigen::Vector3d(sp.machine[0], sp.machine[1], sp.machine[2]);
  pose_.linear() = sp.has_orientation ? Eigen::Quaterniond(sp.orientation[0], sp.orientation[1], sp.orientation[2],
                                                           sp.orientation[3]).toRotationMatrix()
                                      : fixed_orientation_;
  for (int j = 0; j < sp.joint_count && j < n; ++j) solved_[j] = sp.joints[std::size_t(j)];
  if (const kinematics::IkResult r = sp.joint_count == n ? kinematics::IkResult{} : kinematics_.inverse(pose_, q_, solved_); !r) {
    refused_ = sp;
    refusal_ = r;
    phase_.store(Phase::failed, std::memory_order_release);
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
