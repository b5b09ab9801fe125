#pragma once
// The machine's homing in the daemon: the machine file's [homing] plan (HomingPlan) run step by step
// on the drives (hal::Cia402Homing) by a thread of its own, so that the daemon's command thread and its
// status go on meanwhile; which joints are homed; and why motion waits for it on a machine that
// requires homing. `home` without an argument homes every joint, with one an axis (a gantry's axis
// letter: both Y motors) or a joint (its whole step: the motors homed together). A joint is homed
// until the daemon stops (an incremental encoder keeps its count while the drive has power).
#include <atomic>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "hal/CanOpenMaster.hpp"
#include "tools/machine-file/MachineFile.hpp"
#include "tools/nurbsd/JobExecutor.hpp"

namespace nurbsd::daemon {

class MachineHoming {
 public:
  MachineHoming(const machine::MachineFile& machine, hal::CanOpenMaster& master);
  ~MachineHoming() { stop(); }

  bool required() const { return plan_ && plan_->required; }
  // Why a start or an MDI must wait ("" when it need not): the joints not homed yet.
  std::string refusal() const;
  // Starts homing `axes` ("" for all); the drives must be enabled and no job moving.
  ExecutorResult begin(const std::string& axes);
  bool running() const { return running_.load(); }
  // Once after each homing ended: "" when it succeeded or was cancelled, else why it failed.
  std::optional<std::string> take_result();
  // Stops a homing that runs (the drive's homing is interrupted), without waiting: e-stop.
  void cancel() { cancel_.store(true); }
  // cancel() and wait for the thread (the drives back in CSP): abort, shutdown.
  void stop();
  // The joint names homed and not homed, comma-separated ("" for a machine without [homing]).
  std::string homed_names() const { return names(true); }
  std::string not_homed_names() const { return names(false); }

 private:
  // The steps of the plan that hold a joint `axes` names; why not, when none.
  std::vector<std::vector<std::size_t>> steps_for(const std::string& axes, std::string& error) const;
  void run(std::vector<std::vector<std::size_t>> steps);
  std::string names(bool homed) const;

  const machine::MachineFile& machine_;
  hal::CanOpenMaster& master_;
  const std::optional<machine::HomingPlan>& plan_;
  mutable std::mutex mutex_;
  std::vector<bool> homed_;                // by joint
  std::optional<std::string> result_;      // of the last homing, until taken
  std::atomic<bool> running_{false};
  std::atomic<bool> cancel_{false};
  std::thread thread_;
};

}  // namespace nurbsd::daemon
