#pragma once
// The job life cycle of one machine, as pure logic (the daemon asks it, then does the work):
//
//   idle -> loaded -> running <-> paused -> done | aborted       (load again from done/aborted)
//   at rest (idle, loaded, done, aborted) -> jogging | mdi | homing -> back at rest (loaded if a program
//   is loaded, else idle) when the motion ends or is aborted
//   any state -> fault when the executor reports one or on estop; fault is left only by reset -> idle
//   enable / disable (the drives) in any state but running, paused, jogging, mdi and fault; the state stays
//   running -> paused also when the job stands at a program stop (M0, M1, M60, M6): resume goes on
//
// Every verb that does not fit the current state is refused with the reason.
#include <optional>
#include <string>
#include <string_view>

namespace nurbsd::daemon {

enum class JobState { idle, loaded, running, paused, done, aborted, fault, jogging, mdi, homing };
enum class JobVerb { load, start, pause, resume, abort, override_feed, reset, enable, disable, estop, jog, mdi, home,
                     optional_stop, override_spindle };

std::string_view to_string(JobState state);
std::string_view to_string(JobVerb verb);
// The verb a command names ("load", "start", ..., "override", "reset"); nullopt for others.
std::optional<JobVerb> parse_verb(std::string_view text);

class JobStateMachine {
 public:
  JobState state() const { return state_; }
  // The first fault's error while in fault; empty otherwise.
  const std::string& fault_error() const { return fault_error_; }

  // Why `verb` does not fit the current state; empty when it does.
  std::string refusal(JobVerb verb) const;
  // Takes the transition of `verb`, which must fit (throws std::logic_error otherwise).
  void accept(JobVerb verb);
  // The executor says the job ended by itself: running or paused -> done, jogging or mdi -> back at
  // rest. False when no job was active.
  bool job_finished();
  // The job stands at a program stop that waits for the operator: running -> paused. False otherwise.
  bool program_stopped();
  // The executor, a drive or the bus failed: any state -> fault. A later fault keeps the first error.
  void fault(std::string error);

 private:
  // Where a jog or an MDI returns to: loaded while a program waits for start, else idle.
  JobState rest() const;
  JobState state_ = JobState::idle;
  std::string fault_error_;
  bool program_loaded_ = false;  // a program stays loaded through jogs and MDI
};

}  // namespace nurbsd::daemon
