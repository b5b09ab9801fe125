#pragma once
// The real job executor: the machine's drives brought up over CANopen on the bus its DriveBusOpener
// opens (SocketCAN in nurbsd; simulated drives on an in-process bus in nurbsd-sim's `--bus sim`),
// the real-time loop running the CANopen master with the SetpointFollower as its cycle callback, and
// one JobPlanner thread per started job feeding it.
//
//   daemon thread ── load: dry run (interpreter, limits, kinematics) ── start: JobPlanner thread
//   JobPlanner ── SpscQueue<MotionSetpoint> ──> RealtimeLoop: follower (IK) -> Cia402Master -> RPDOs
//
// Every fault latches in the master's FaultLatch, from whichever thread finds it: the master's own
// (heartbeat, EMCY, following error, a drive leaving Operation enabled, missing TPDOs, an implausible
// position, bus off) and the follower's (starved queue, planner deadline, planner exception, inverse
// kinematics). A drive fault the planner survives stops the other drives along the path (the planner's
// jerk-limited abort); any other stops every drive on its quick-stop ramp at the next cycle. Nothing is
// enabled or moves again before reset and a new start. The drives come up disabled unless the
// machine file's [bus] enable_at_start says otherwise.
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "hal/BusConfig.hpp"
#include "hal/CanOpenMaster.hpp"
#include "hal/RealtimeLoop.hpp"
#include "tools/machine-file/MachineFile.hpp"
#include "tools/machine-file/ProgramTrajectory.hpp"
#include "tools/nurbsd/BusSpec.hpp"
#include "tools/nurbsd/DaemonMain.hpp"
#include "tools/nurbsd/DriveBus.hpp"
#include "tools/nurbsd/JobExecutor.hpp"
#include "tools/nurbsd/JogCommand.hpp"
#include "tools/nurbsd/JobPlanner.hpp"
#include "tools/nurbsd/MachineHoming.hpp"
#include "tools/nurbsd/MdiSession.hpp"
#include "tools/nurbsd/ProgramDryRun.hpp"
#include "tools/nurbsd/SetpointFollower.hpp"

namespace nurbsd::daemon {

class MotionJobExecutor final : public JobExecutor {
 public:
  struct Options {
    std::chrono::milliseconds enable_timeout{5000};  // drives to Operation enabled at start-up and reset
    // Every drive's first position after the loop starts (locking the process's memory comes first,
    // which takes seconds on an emulated CPU).
    std::chrono::milliseconds first_position_timeout{30000};
    std::chrono::milliseconds stop_timeout{10000};   // shutdown waits this long for motion to end
  };

  // Opens the bus, brings up the machine's drives (enabled only with [bus] enable_at_start), starts the loop. Throws
  // std::runtime_error with what failed (a machine without [bus] and [[drives]] among them).
  MotionJobExecutor(std::shared_ptr<const machine::MachineFile> machine, const BusSpec& bus,
                    const DriveBusOpener& open_bus, Options options);
  MotionJobExecutor(std::shared_ptr<const machine::MachineFile> machine, const BusSpec& bus,
                    const DriveBusOpener& open_bus)
      : MotionJobExecutor(std::move(machine), bus, open_bus, Options{}) {}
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
  ExecutorResult enable() override;
  ExecutorResult disable() override;
  ExecutorResult start_at(int line, bool check) override;
  ExecutorResult emergency_stop() override;
  void trip_emergency_stop() noexcept override { master_->request_emergency_stop(); }
  ExecutorResult jog(const std::string& argument) override;
  ExecutorResult mdi(const std::string& lines) override;
  ExecutorResult home(const std::string& axes) override;
  void poll(ExecutorSnapshot& snapshot) override;
  void shutdown() override;

  // Diagnostics (tests, logs).
  const machine::MachineFile& machine() const { return machine_; }
  hal::RealtimeLoop::Stats loop_stats() const { return loop_->stats(); }
  std::uint64_t starved_cycles() const { return follower_->starved_cycles(); }
  bool drives_enabled() const { return master_->enabled(); }

 private:
  struct Loaded {
    ProgramText program;
    DryRun plan;
    Eigen::Vector3d at = Eigen::Vector3d::Zero();  // where the machine stood when it was validated
    std::optional<kinematics::JointVector> joints;  // a robot's joints there (a KRL program starts from them)
    std::uint64_t kept_version = 0;  // the parameter file's state it was validated with
  };
  struct Jog {
    JogCommand command;
    std::chrono::steady_clock::time_point alive_until;  // a continuous jog stops after this
    bool stopping = false;
  };
  // The machine's position from the joints the loop reports (machine coordinates).
  Eigen::Vector3d machine_position() const;
  // The joints the drives are commanded to (a KRL program starts from them).
  kinematics::JointVector joint_position() const;
  // Leaves the job: its planner thread is stopped and the loop follows nothing.
  void drop_job();
  // The machine's parameter file or tool table file is damaged: why no job runs; else empty.
  std::string parameter_refusal() const;
  // The job's offsets and homes into the parameter file, and its tool table into the tool table
  // file, once its planning has ended (done, aborted or faulted: as LinuxCNC writes its var file at
  // a program's end); once per job. Jogs and a run from a line's approach keep nothing.
  void keep_parameters();
  // The tools the job changed: logged one by one (the operator sees them), and kept.
  void keep_tools(const interp::ToolTable& tools);
  bool moving() const;
  // Runs `program` (validated: plan) as the next job from where the machine stands.
  // first_line / start: run from a line of a program planned from where it started.
  ExecutorResult run_job(const ProgramText& program, const DryRun& plan, std::int32_t first_line = 0,
                         std::optional<machine::ProgramTrajectory::Start> start = {});
  // A continuous jog whose keep-alive stopped: the jerk-limited stop on its path.
  void watch_dead_man();
  ExecutorResult act(JobPlanner::Action action, double factor = 1.0);
  bool wait_enabled(std::chrono::milliseconds timeout) const;
  // The latched fault as the status shows it, with what only the daemon knows (planner message, pose).
  std::string describe_fault(const hal::DriveFault& fault) const;
  void poll_machine_codes(ExecutorSnapshot& snapshot) const;

  std::shared_ptr<const machine::MachineFile> machine_file_;
  const machine::MachineFile& machine_;
  const hal::BusConfig& bus_config_;
  Options options_;
  std::shared_ptr<void> drives_;  // the bus's far end, if in-process: outlives the master
  std::shared_ptr<hal::CanBus> bus_;
  std::unique_ptr<hal::CanOpenMaster> master_;
  std::unique_ptr<SetpointFollower> follower_;
  std::unique_ptr<hal::RealtimeLoop> loop_;
  std::unique_ptr<MachineHoming> homing_;

  std::optional<Loaded> loaded_;
  ProgramText running_;         // the job's program (the planner reads it while it runs)
  std::optional<Jog> jog_;      // the job is this jog
  struct AfterApproach {
    Loaded program;
    std::int32_t first_line = 0;  // > 0: the whole program planned from its start, sent from this line
  };
  std::optional<AfterApproach> after_approach_;  // run from a line: the program, once the approach job ended
  MdiSession mdi_;
  std::unique_ptr<JobPlanner> job_;
  std::uint32_t job_id_ = 0;
  std::uint32_t kept_job_ = 0;      // the last job whose parameters were kept
  std::uint64_t kept_version_ = 0;  // counts the parameter and tool table files' replacements
  double job_length_mm_ = 0.0;
  double feed_override_ = 1.0;
  double spindle_override_ = 1.0;
  bool optional_stop_ = true;      // from the machine file until switched
  bool ended_job_stopped_ = false; // the spindle and outputs were switched off at the job's end
  Eigen::Vector3d offset_mm_ = Eigen::Vector3d::Zero();  // machine - program, for status at rest
  std::string fault_;
  hal::DriveFault::Kind fault_kind_ = hal::DriveFault::Kind::none;
  BusSpec bus_spec_;
  PlannerFaultHook fault_hook_;
  bool shut_down_ = false;
};

// The daemon's executor factory for main(): a MotionJobExecutor on the buses `open_bus` opens.
ExecutorFactory motion_executor_factory(DriveBusOpener open_bus);

}  // namespace nurbsd::daemon
