#pragma once
// The real job executor: the machine file's drives brought up over CANopen (SocketCAN, or simulated
// drives on the in-process bus for `--bus sim`), the real-time loop running the CANopen master with
// the SetpointFollower as its cycle callback, and one JobPlanner thread per started job feeding it.
//
//   daemon thread ── load: dry run (interpreter, limits, kinematics) ── start: JobPlanner thread
//   JobPlanner ── SpscQueue<MotionSetpoint> ──> RealtimeLoop: follower (IK) -> Cia402Master -> RPDOs
//
// Faults of the master (heartbeat, EMCY, following error, bus) stop every drive on its quick-stop
// ramp there and then; a planner failure does the same through the master.
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "hal/BusConfig.hpp"
#include "hal/CanOpenMaster.hpp"
#include "hal/RealtimeLoop.hpp"
#include "tools/machine-file/MachineFile.hpp"
#include "tools/nurbsd/BusSpec.hpp"
#include "tools/nurbsd/JobExecutor.hpp"
#include "tools/nurbsd/JobPlanner.hpp"
#include "tools/nurbsd/ProgramDryRun.hpp"
#include "tools/nurbsd/SetpointFollower.hpp"
#include "tools/nurbsd/SimulatedDrives.hpp"

namespace nurbsd::daemon {

class MotionJobExecutor final : public JobExecutor {
 public:
  struct Options {
    std::chrono::milliseconds enable_timeout{5000};  // drives to Operation enabled at start-up and reset
    std::chrono::milliseconds stop_timeout{10000};   // shutdown waits this long for motion to end
    double lead_s = 0.04;                             // how far the planner runs ahead of the loop
  };

  // Loads the machine file, opens the bus, brings up and enables the drives, starts the loop.
  // Throws (std::runtime_error and kin) with what failed.
  MotionJobExecutor(const std::filesystem::path& machine_file, const BusSpec& bus, Options options);
  MotionJobExecutor(const std::filesystem::path& machine_file, const BusSpec& bus)
      : MotionJobExecutor(machine_file, bus, Options{}) {}
  ~MotionJobExecutor() override;

  ExecutorResult load(const ProgramText& program) override;
  ExecutorResult start() override;
  ExecutorResult pause() override;
  ExecutorResult resume() override;
  ExecutorResult abort() override;
  ExecutorResult set_feed_override(double factor) override;
  ExecutorResult set_optional_stop(bool on) override;
  ExecutorResult set_spindle_override(double factor) override;
  ExecutorResult reset() override;
  void poll(ExecutorSnapshot& snapshot) override;
  void shutdown() override;

  // Diagnostics (tests, logs).
  const machine::MachineFile& machine() const { return machine_; }
  hal::RealtimeLoop::Stats loop_stats() const { return loop_->stats(); }
  std::uint64_t starved_cycles() const { return follower_->starved_cycles(); }
  SimulatedDrives* simulated_drives() { return sim_.get(); }

 private:
  struct Loaded {
    ProgramText program;
    DryRun plan;
  };
  // The machine's position from the joints the loop reports (machine coordinates).
  Eigen::Vector3d machine_position() const;
  // The joints the drives are commanded to (a KRL program starts from them).
  kinematics::JointVector joint_position() const;
  // Leaves the job: its planner thread is stopped and the loop follows nothing.
  void drop_job();
  bool moving() const;
  ExecutorResult act(JobPlanner::Action action, double factor = 1.0);
  bool wait_enabled(std::chrono::milliseconds timeout) const;
  void poll_machine_codes(ExecutorSnapshot& snapshot) const;

  machine::MachineFile machine_;
  hal::BusConfig bus_config_;
  Options options_;
  std::unique_ptr<SimulatedDrives> sim_;
  std::shared_ptr<hal::CanBus> bus_;
  std::unique_ptr<hal::CanOpenMaster> master_;
  std::unique_ptr<SetpointFollower> follower_;
  std::unique_ptr<hal::RealtimeLoop> loop_;

  std::optional<Loaded> loaded_;
  std::unique_ptr<JobPlanner> job_;
  std::uint32_t job_id_ = 0;
  double job_length_mm_ = 0.0;
  double feed_override_ = 1.0;
  double spindle_override_ = 1.0;
  bool optional_stop_ = true;      // from the machine file until switched
  bool ended_job_stopped_ = false; // the spindle and outputs were switched off at the job's end
  Eigen::Vector3d offset_mm_ = Eigen::Vector3d::Zero();  // machine - program, for status at rest
  std::string fault_;
  bool shut_down_ = false;
};

}  // namespace nurbsd::daemon
