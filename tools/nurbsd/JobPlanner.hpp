#pragma once
// The planning side of one job, on its own thread: the machine's ProgramTrajectory (interpreter ->
// lookahead -> interpolator, as nurbs-plan and the dry run run it), run a fixed lead ahead of the
// real-time loop, whose setpoints go through the follower's SPSC queue. Operator actions (feed
// hold, resume, abort, override) are posted by the daemon thread and applied on the planning thread
// at the interpolator's time, so they act on the path a lead (a few tens of ms) after the command.
// The producer of the queue is this thread only.
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <thread>

#include "hal/SpscQueue.hpp"
#include "tools/machine-file/MachineCodeRunner.hpp"
#include "tools/machine-file/MachineFile.hpp"
#include "tools/machine-file/ProgramTrajectory.hpp"
#include "tools/nurbsd/MotionSetpoint.hpp"
#include "tools/nurbsd/PlannerFaultHook.hpp"
#include "tools/nurbsd/ProgramPath.hpp"
#include "tools/nurbsd/SetpointFollower.hpp"

namespace nurbsd::daemon {

class JobPlanner {
 public:
  enum class Action { hold, resume, abort, set_override, set_spindle_override, set_optional_stop };
  struct Options {
    std::uint32_t job = 1;
    std::size_t lead_cycles = 40;  // setpoints kept queued ahead of the loop
    double feed_override = 1.0;
    // Where a robot's joints stand (KRL programs start there); empty: from start_machine.
    std::optional<kinematics::JointVector> start_joints;
    // The real-time side watching this thread: progress stamps, a failure at once, the abort it asks
    // for after a drive fault. May be null (no watch).
    SetpointFollower* follower = nullptr;
    // Tests only (nurbsd's environment NURBSD_TEST_PLANNER_FAULT): fail on purpose at a plan time.
    PlannerFaultHook fault_hook;
    // Run from a line: the setpoints before this line's first are planned, not sent (the machine
    // stands where that line starts, at rest, after an approach).
    std::int32_t first_line = 0;
    double spindle_override = 1.0;
    bool optional_stop = true;
    // The spindle drive's velocity actual, rpm (read on the planning thread); empty: no spindle drive.
    std::function<double()> spindle_actual_rpm;
  };

  // The machine codes where the job's motion has got to, for the status.
  struct CodesStatus {
    std::string stop;          // why it stands, if it does
    bool needs_resume = false; // only the operator's resume lets it go on
    machine::MachineIo io;
    double spindle_rpm = 0.0;  // commanded, the override applied
    bool optional_stop = true;
  };

  // Keeps references to machine and queue; `primed` is called once the first lead is queued (or the
  // whole job, if shorter). start_machine: where the machine stands.
  JobPlanner(const ProgramText& program, const machine::MachineFile& machine, const Eigen::Vector3d& start_machine,
             hal::SpscQueue<MotionSetpoint>& queue, Options options, std::function<void()> primed);
  ~JobPlanner();  // stops the thread
  JobPlanner(const JobPlanner&) = delete;
  JobPlanner& operator=(const JobPlanner&) = delete;

  // Daemon thread: applied on the planning thread; waits for its answer (an empty string when the
  // lookahead took it, else why not).
  std::string act(Action action, double factor = 1.0);
  // The planner threw (a program error that got past load, an internal failure): why; else empty.
  std::string failure() const;
  // Every setpoint of the job, the last included, is queued.
  bool complete() const;
  CodesStatus codes_status() const;
  // Ends the planning thread (an abort's stop, a fault); the queued setpoints stay queued.
  void stop();
  // A G-code job's parameters for the parameter file, once the planning thread has ended (the last
  // setpoint queued, a failure, stop()): as far as the interpreter read, which at the end of a
  // job is the whole program. Empty before, and for KRL.
  std::optional<std::map<int, double>> persistent_parameters() const;
  // Its tool table (G10 L1/L10/L11 included) likewise.
  std::optional<interp::ToolTable> tool_table() const;

 private:
  struct Request {
    Action action;
    double factor;
    std::uint64_t id;
  };
  void run(std::stop_token stop);
  // One more setpoint into the queue (false: the queue is full).
  bool produce();
  void apply(const Request& r);
  // Stamps progress for the watchdog and plans the abort the real-time side asks for.
  void answer_watch();
  std::int64_t now_ns() const;
  double plan_time() { return motion_.trajectory().time(); }

  const machine::MachineFile& machine_;
  std::istringstream text_;
  machine::ProgramTrajectory motion_;
  machine::MachineCodeRunner codes_;  // the program's machine codes, as the motion reaches them
  double spindle_override_;
  std::uint64_t published_waits_ = ~0ull;  // what codes_status() was made from
  bool published_waiting_ = false;
  machine::MachineIo published_io_;
  // The spindle's wait ends once the drive reports the commanded speed.
  void check_spindle();
  // codes_status() from the runner, when it changed.
  void publish_codes();
  hal::SpscQueue<MotionSetpoint>& queue_;
  Options options_;
  std::function<void()> primed_;
  std::size_t produced_ = 0;
  bool pushed_last_ = false;
  std::optional<MotionSetpoint> unsent_;  // produced, but the queue was full
  std::stop_token stop_;

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::optional<Request> request_;
  std::uint64_t next_id_ = 0, answered_id_ = 0;
  std::string answer_;
  std::string failure_;
  bool complete_ = false;
  CodesStatus codes_status_;
  bool ended_ = false;
  std::optional<std::map<int, double>> kept_;
  std::optional<interp::ToolTable> kept_tools_;
  std::jthread thread_;
};

}  // namespace nurbsd::daemon
