#pragma once
// The machine codes of a running program, applied as its motion reaches them. The path's stops
// (planner::PathPlanner::take_stop) carry the numbers under which the program source kept the
// codes (interp::ProgramStops): each applies, when the interpolator's time reaches its stop, to the
// state the machine is commanded to (MachineIo), and holds the motion there while it waits: for the
// operator (M0, M60, M6 to another tool, M1 while the optional-stop switch is on) or for the spindle
// to reach its speed. nurbs-plan, the daemon's dry run and its jobs each run one on the thread that
// runs their planner and interpolator.

#include <cstdint>
#include <optional>
#include <string>

#include "tools/machine-file/MachineIo.hpp"
#include "interp/ProgramStops.hpp"
#include "planner/trajectory/PathPlanner.hpp"

namespace nurbsd::machine {

// A stop the motion stands at until something lets it go on.
struct ProgramWait {
  interp::StopWait kind = interp::StopWait::none;
  std::string reason;        // "M0 at line 12", "change to tool 2 (M6 at line 3)"
  int line = 0;
  double since_s = 0.0;      // plan time the machine came to rest there
  double spindle_rpm = 0.0;  // spindle_at_speed: the commanded speed (signed)
};

class MachineCodeRunner {
 public:
  struct Options {
    bool optional_stop = true;      // the switch M1 obeys (the machine file's default)
    bool resume_by_itself = false;  // operator stops go on at once (a dry run: nobody presses resume)
  };

  // Keeps a reference to stops.
  MachineCodeRunner(interp::ProgramStops& stops, Options options) : stops_(&stops), options_(options) {}

  // The interpolator is at plan time t: every stop the motion has reached by then applies its codes;
  // those that need not wait let the motion go on.
  void advance(planner::PathPlanner& planner, double t);
  // The operator's resume at a stop that waits for one: the motion goes on from now. False when the
  // motion stands at no such stop (a resume then means a feed hold's).
  bool resume(planner::PathPlanner& planner, double now);
  // The spindle runs at its commanded speed: a wait for it ends now.
  void spindle_ready(planner::PathPlanner& planner, double now);
  // An abort, a fault or the job's end: spindle and coolant off (the outputs stay as they are).
  void stop_machine();
  // An abort: stop_machine, and a stop the motion stands at waits no more (the abort ends the job there).
  void abort();

  const MachineIo& io() const { return io_; }
  // The stop the motion stands at, if it waits; empty while it moves.
  const std::optional<ProgramWait>& waiting() const { return waiting_; }
  // How many waits have begun so far (a new one is told once).
  std::uint64_t waits() const { return waits_; }
  // How many stops reached so far command the machine (spindle, coolant, outputs, tools) or stop
  // the program; an M2 alone does not.
  std::uint64_t commanding_stops() const { return commanding_stops_; }
  bool optional_stop() const { return options_.optional_stop; }
  // An M1 already waiting is left alone: the switch decides when the motion reaches one.
  void set_optional_stop(bool on) { options_.optional_stop = on; }

 private:
  void apply(const interp::MachineEvent& event);
  void release(planner::PathPlanner& planner, double now);
  void finish_tool_change();

  interp::ProgramStops* stops_;
  Options options_;
  MachineIo io_;
  std::optional<ProgramWait> waiting_;
  std::optional<int> changing_to_;  // M6 reached, the operator not done yet
  std::uint64_t waits_ = 0;
  std::uint64_t commanding_stops_ = 0;
};

}  // namespace nurbsd::machine
