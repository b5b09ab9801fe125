#pragma once
// The real-time side of a job, as the RealtimeLoop's cycle callback: each cycle the next setpoint
// from the planning thread's queue -> inverse kinematics of its pose (its orientation, or the
// machine's fixed one) seeded with the last joints -> joint targets, which the CANopen master turns
// into counts and RPDOs. It never waits for the planner, and watches it: an empty queue while moving
// (starved), a planning thread that made no progress within its deadline, and a pose the inverse
// kinematics refuses each raise a fault into the master's FaultLatch (lock-free) that stops every drive
// at once. After a drive fault the planner survives, it asks the planner for the jerk-limited abort
// and follows it to rest while the master keeps the other drives enabled. No allocation, no lock; the
// daemon thread reads what it reports through relaxed atomics.
#include <array>
#include <atomic>
#include <cstdint>
#include <climits>

#include "hal/AuxiliaryIo.hpp"
#include "hal/CycleInterface.hpp"
#include "hal/FaultLatch.hpp"
#include "hal/SpscQueue.hpp"
#include "kinematics/MachineKinematics.hpp"
#include "tools/nurbsd/MotionSetpoint.hpp"

namespace nurbsd::daemon {

class SetpointFollower final : public hal::CycleCallback {
 public:
  enum class Phase { idle, waiting, following, ended, failed };

  // Keeps a reference to the machine's kinematics. queue_capacity: setpoints the planner may run ahead.
  // auxiliary (kept, may be null): where each followed setpoint's spindle speed and outputs go.
  SetpointFollower(const kinematics::MachineKinematics& machine, std::size_t queue_capacity,
                   hal::AuxiliaryIo* auxiliary = nullptr);

  hal::SpscQueue<MotionSetpoint>& queue() { return queue_; }

  // Where the faults the follower finds go (the master's latch); none: not reported.
  void report_faults_to(hal::FaultLatch* latch) { faults_ = latch; }
  // Planning-thread watchdog: the planner stamps progress (CLOCK_MONOTONIC ns) at least every
  // `deadline_ns` while a job follows, else the job faults. starved_limit: empty-queue cycles tolerated.
  void set_planner_deadline(std::int64_t deadline_ns, std::uint32_t starved_limit) {
    deadline_ns_ = deadline_ns;
    starved_limit_ = starved_limit;
  }
  // The planning thread's side.
  void planner_progress(std::int64_t now_ns) { progress_ns_.store(now_ns, std::memory_order_release); }
  // Every setpoint of the job is queued: the planning thread has nothing left to do.
  void planner_done() { progress_ns_.store(INT64_MAX, std::memory_order_release); }
  // The planner threw: a fault at once (the loop stops the drives at its next cycle).
  void planner_failed();
  // Set while a fault stop along the path wants the planner's abort; the planner answers
  // abort_answered(true) once it plans the stop, (false) when it cannot.
  bool abort_wanted() const { return abort_.load(std::memory_order_acquire) == abort_asked; }
  void abort_answered(bool planned) { abort_.store(planned ? abort_planned : abort_refused, std::memory_order_release); }

  // Daemon thread. Follow the setpoints of `job` once the planner says the queue is primed.
  void begin(std::uint32_t job);
  void primed() { primed_.store(true, std::memory_order_release); }
  // Stop following: the drives hold the last target (used after a fault or a planner failure).
  void cancel() { job_.store(0, std::memory_order_release); }

  void update(const hal::CycleContext& context, hal::JointIo& joints) noexcept override;

  // Any thread.
  Phase phase() const { return phase_.load(std::memory_order_acquire); }
  std::uint64_t starved_cycles() const { return starved_.load(std::memory_order_relaxed); }
  // The setpoint the inverse kinematics refused (phase failed), and why.
  MotionSetpoint refused() const;
  kinematics::IkResult refusal() const;
  struct Report {
    std::array<double, 3> program{};
    std::array<double, kinematics::kMaxJoints> joints{};  // mm or deg: targets while enabled, else actual
    int joint_count = 0;
    double s = 0.0, v = 0.0;
    std::int32_t line = 0;
    bool enabled = false;
    bool at_stop = false;  // the setpoint followed is one of a program stop's (MotionSetpoint::at_stop)
  };
  Report report() const;

 private:
  void publish(const hal::JointIo& io);
  void raise(hal::DriveFault::Kind kind, const hal::CycleContext& context, std::int64_t value = 0, std::int64_t limit = 0);
  static constexpr int abort_none = 0, abort_asked = 1, abort_planned = 2, abort_refused = 3;

  const kinematics::Kinematics& kinematics_;
  hal::AuxiliaryIo* auxiliary_;
  hal::SpscQueue<MotionSetpoint> queue_;
  kinematics::JointVector q_;        // last commanded joints (rad / mm), the seed of the next inverse
  kinematics::JointVector solved_;
  Eigen::Isometry3d pose_ = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d fixed_orientation_;  // the machine's, for setpoints without their own
  std::uint32_t following_job_ = 0;
  std::atomic<std::uint32_t> job_{0};
  std::atomic<bool> primed_{false};
  std::atomic<Phase> phase_{Phase::idle};
  std::atomic<std::uint64_t> starved_{0};
  std::uint32_t starved_in_a_row_ = 0;
  hal::FaultLatch* faults_ = nullptr;
  std::int64_t deadline_ns_ = 0;  // 0: no watchdog
  std::uint32_t starved_limit_ = 0;
  std::atomic<std::int64_t> progress_ns_{0};
  std::atomic<int> abort_{abort_none};

  std::array<std::atomic<double>, 3> program_{};
  std::array<std::atomic<double>, kinematics::kMaxJoints> joints_{};
  std::atomic<double> s_{0.0}, v_{0.0};
  std::atomic<std::int32_t> line_{0};
  std::atomic<bool> at_stop_{false};
  std::atomic<bool> enabled_{false};
  // Written by the loop before phase_ becomes failed (release), read after (acquire).
  MotionSetpoint refused_;
  kinematics::IkResult refusal_;
};

}  // namespace nurbsd::daemon
