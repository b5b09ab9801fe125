#include "tools/machine-file/MachineCodeRunner.hpp"

namespace nurbsd::machine {

namespace {
// The interpolator's clock sums cycles: a stop planned to the nanosecond is reached on its cycle.
constexpr double slack_s = 1e-9;

bool commands_machine(const interp::ProgramStop& stop) {
  using K = interp::EventKind;
  if (stop.wait != interp::StopWait::none) return true;
  for (const interp::MachineEvent& e : stop.events)
    if (e.kind != K::program_end && e.kind != K::nurbs_method && e.kind != K::constant_rpm) return true;
  return false;
}
}  // namespace

void MachineCodeRunner::apply(const interp::MachineEvent& event) {
  using K = interp::EventKind;
  switch (event.kind) {
    case K::spindle_speed: io_.spindle_rpm = event.value; break;
    case K::spindle_clockwise: io_.spindle_direction = 1; break;
    case K::spindle_counter_clockwise: io_.spindle_direction = -1; break;
    case K::spindle_stop: io_.spindle_direction = 0; break;
    case K::coolant_mist: io_.mist = true; break;
    case K::coolant_flood: io_.flood = true; break;
    case K::coolant_off: io_.mist = io_.flood = false; break;
    case K::tool_select: io_.selected_tool = static_cast<int>(event.value); break;
    case K::tool_change:
      // The tool is in the spindle once the change is done: when the motion goes on.
      changing_to_ = static_cast<int>(event.value);
      io_.spindle_direction = 0;  // the change stops the spindle
      break;
    case K::tool_set: io_.tool = static_cast<int>(event.value); break;
    case K::output_on: io_.outputs |= 1u << static_cast<unsigned>(event.value); break;
    case K::output_off: io_.outputs &= ~(1u << static_cast<unsigned>(event.value)); break;
    case K::program_end: stop_machine(); break;
    default: break;
  }
}

void MachineCodeRunner::advance(planner::PathPlanner& planner, double t) {
  while (!waiting_) {
    const std::optional<planner::PlannedStop> reached = planner.take_stop(t + slack_s);
    if (!reached) return;
    std::optional<interp::ProgramStop> stop = reached->event ? stops_->take(reached->event) : std::nullopt;
    if (stop) {
      for (const interp::MachineEvent& e : stop->events) apply(e);
      if (commands_machine(*stop)) ++commanding_stops_;
    }
    if (!reached->wait) continue;
    const interp::StopWait kind = stop ? stop->wait : interp::StopWait::operator_resume;
    const bool waits = kind == interp::StopWait::spindle_at_speed ||
                       (kind == interp::StopWait::optional_stop ? options_.optional_stop && !options_.resume_by_itself
                                                                : !options_.resume_by_itself);
    if (!waits) {
      finish_tool_change();
      planner.release_stop(t);
      continue;
    }
    waiting_ = ProgramWait{kind, stop ? stop->reason : "a program stop", reached->line, reached->t,
                           stop ? stop->spindle_rpm : 0.0};
    ++waits_;
  }
  if (!waiting_) finish_tool_change();
}

void MachineCodeRunner::finish_tool_change() {
  if (changing_to_) io_.tool = *changing_to_;
  changing_to_.reset();
}

void MachineCodeRunner::release(planner::PathPlanner& planner, double now) {
  waiting_.reset();
  finish_tool_change();
  planner.release_stop(now);
  advance(planner, now);  // the next stop may be here already
}

bool MachineCodeRunner::resume(planner::PathPlanner& planner, double now) {
  if (!waiting_ || waiting_->kind == interp::StopWait::spindle_at_speed) return false;
  release(planner, now);
  return true;
}

void MachineCodeRunner::spindle_ready(planner::PathPlanner& planner, double now) {
  if (waiting_ && waiting_->kind == interp::StopWait::spindle_at_speed) release(planner, now);
}

void MachineCodeRunner::abort() {
  stop_machine();
  waiting_.reset();
  changing_to_.reset();
}

void MachineCodeRunner::stop_machine() {
  io_.spindle_direction = 0;
  io_.mist = io_.flood = false;
}

}  // namespace nurbsd::machine
