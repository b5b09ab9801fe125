#pragma once
// The motion pipeline behind a job, as the daemon sees it: interpreter -> lookahead ->
// interpolator -> kinematics -> CANopen. The daemon decides whether a verb fits the job state;
// the executor does it (or says why it cannot) and reports progress and faults when polled.
// All calls come from the daemon's command thread, at 25 Hz or more and on every command; none
// is on the real-time path, and each returns promptly (status stops while one runs).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "tools/nurbsd/ProgramPath.hpp"

namespace nurbsd::daemon {

struct ExecutorResult {
  bool ok = true;
  std::string message;  // why not, when !ok (file:line:col where there is a source)

  static ExecutorResult success() { return {}; }
  static ExecutorResult failure(std::string why) { return {false, std::move(why)}; }
};

struct ExecutorSnapshot {
  double progress = 0.0;             // 0..1 along the loaded job
  std::int32_t line = 0;             // program line being executed, 1-based; 0 before start
  std::array<double, 3> position{};  // tool position, mm, program coordinates
  std::vector<double> joints;        // joint positions, mm or deg, in machine-file order
  double feed_mm_s = 0.0;            // current path speed
  std::uint64_t cycles = 0;          // real-time cycles run
  std::uint64_t overruns = 0;        // cycles that missed their deadline
  double max_cycle_us = 0.0;         // longest cycle so far
  bool finished = false;             // the started job reached its end and stands still; false again after load
  // A machine with [homing]: its joints homed and not homed, comma-separated; both empty without.
  std::string homed;
  std::string not_homed;
  std::string fault;                 // a drive, the bus or the planner failed; empty again after reset
  // The machine codes: why the job stands at a stop ("M0 at line 12", "change to tool 2 (M6 at line 3)",
  // "spindle coming up to ..."), and whether only a resume lets it go on.
  std::string stop;
  bool stop_needs_resume = false;
  double spindle_commanded_rpm = 0.0;  // sent to the drive, the override applied (signed: M4 negative)
  double spindle_actual_rpm = 0.0;     // the drive's velocity actual
  std::string spindle_direction = "off";  // "cw" (M3), "ccw" (M4), "off"
  bool spindle_at_speed = false;
  double spindle_override = 1.0;
  bool mist = false, flood = false;
  std::uint32_t outputs = 0;           // M62-M65: bit n is P n
  bool optional_stop = true;           // M1 stops
  std::int32_t tool = 0;               // in the spindle
};

class JobExecutor {
 public:
  virtual ~JobExecutor() = default;

  // Validates the whole program (interpreter, limits, kinematics) and keeps it as the next job,
  // replacing any loaded one. Nothing moves.
  virtual ExecutorResult load(const ProgramText& program) = 0;
  // Starts the loaded job from its beginning.
  virtual ExecutorResult start() = 0;
  // Decelerates along the path to a stop that resume continues from.
  virtual ExecutorResult pause() = 0;
  virtual ExecutorResult resume() = 0;
  // Controlled stop along the path; the job ends.
  virtual ExecutorResult abort() = 0;
  // Feed override factor, 0 to 2 (checked by the daemon); applies to the current and later jobs.
  virtual ExecutorResult set_feed_override(double factor) = 0;
  // The optional-stop switch (M1) and the spindle speed override (0.5 to 1.2, checked by the daemon);
  // both apply to the current and later jobs.
  virtual ExecutorResult set_optional_stop(bool on) {
    (void)on;
    return ExecutorResult::failure("this executor has no optional-stop switch");
  }
  virtual ExecutorResult set_spindle_override(double factor) {
    (void)factor;
    return ExecutorResult::failure("this executor has no spindle");
  }
  // Clears a fault (bus restarted where the kernel allows); the drives stay disabled and no job is
  // loaded afterwards: only a new start moves anything.
  virtual ExecutorResult reset() = 0;
  // Brings the drives to Operation enabled holding where they stand (start does it too), or disables them.
  virtual ExecutorResult enable() { return ExecutorResult::success(); }
  virtual ExecutorResult disable() { return ExecutorResult::success(); }
  // E-stop: every drive to quick stop at the next cycle, without planning; the job is dropped and
  // the fault ("e-stop") latched until reset. Never refused by the daemon.
  virtual ExecutorResult emergency_stop() { return ExecutorResult::failure("this executor has no drives to stop"); }
  // The same stop from any thread (the daemon's e-stop listener, ahead of every queue); only
  // requests the quick stop, which emergency_stop() then latches.
  virtual void trip_emergency_stop() noexcept {}
  // Starts the loaded (G-code) program at `line`: the modal state from the lines before, a safe
  // approach to where the line starts (RunFromLine.hpp), then the program from there. check: only
  // validates both and says what the approach does; nothing moves.
  virtual ExecutorResult start_at(int line, bool check) {
    return ExecutorResult::failure("start at line " + std::to_string(line) + ": this executor cannot");
  }
  // Moving by hand, from where the machine stands (a loaded program stays loaded):
  // `jog` argument (JogCommand.hpp); a repeated continuous jog is its keep-alive.
  virtual ExecutorResult jog(const std::string& argument) {
    return ExecutorResult::failure("jog '" + argument + "': this executor cannot jog");
  }
  // One or more program lines separated by '|', validated as LOAD validates a program, modal state
  // kept from the MDI commands before.
  virtual ExecutorResult mdi(const std::string& lines) {
    return ExecutorResult::failure("mdi '" + lines + "': this executor cannot run MDI");
  }
  // Homes the machine as its [homing] says: every joint (`axes` empty), or one axis or joint, in the
  // background; poll() reports the end (finished) or the failure (a fault).
  virtual ExecutorResult home(const std::string& axes) {
    return ExecutorResult::failure("home '" + axes + "': this executor cannot home");
  }
  // Fills `snapshot` with the current progress and any fault.
  virtual void poll(ExecutorSnapshot& snapshot) = 0;
  // Daemon exit: stops motion along the path, disables the drives.
  virtual void shutdown() = 0;
};

}  // namespace nurbsd::daemon
