#include "tools/nurbsd/JobStateMachine.hpp"

#include <array>
#include <stdexcept>
#include <utility>

namespace nurbsd::daemon {

namespace {

constexpr std::array<std::pair<JobVerb, std::string_view>, 15> verb_names{{
    {JobVerb::load, "load"},
    {JobVerb::start, "start"},
    {JobVerb::pause, "pause"},
    {JobVerb::resume, "resume"},
    {JobVerb::abort, "abort"},
    {JobVerb::override_feed, "override"},
    {JobVerb::reset, "reset"},
    {JobVerb::enable, "enable"},
    {JobVerb::disable, "disable"},
    {JobVerb::estop, "estop"},
    {JobVerb::jog, "jog"},
    {JobVerb::mdi, "mdi"},
    {JobVerb::home, "home"},
    {JobVerb::optional_stop, "optional-stop"},
    {JobVerb::override_spindle, "spindle-override"},
}};

struct Transition {
  std::optional<JobState> next;  // nullopt: refused
  std::string_view refusal;
};

constexpr Transition to(JobState next) { return {next, {}}; }
constexpr Transition refuse(std::string_view why) { return {std::nullopt, why}; }

// The whole table; fault is handled before it (only reset leaves fault, estop enters it from anywhere).
// `rest`: where a jog or an MDI returns to.
Transition transition(JobState s, JobVerb v, JobState rest) {
  using S = JobState;
  const bool active = s == S::running || s == S::paused;
  const bool ended = s == S::done || s == S::aborted;
  const bool at_rest = s == S::idle || s == S::loaded || ended;
  const bool manual = s == S::jogging || s == S::mdi || s == S::homing;
  switch (v) {
    case JobVerb::load:
      if (active) return refuse("a job is active: abort it before loading another program");
      if (manual) return refuse("the machine is moving by hand: wait for the end or abort it");
      return to(S::loaded);
    case JobVerb::estop:
      return to(S::fault);
    case JobVerb::jog:
      if (at_rest || s == S::jogging) return to(S::jogging);
      if (active) return refuse("a job is active: jog only between jobs");
      if (s == S::homing) return refuse("the machine is homing: wait for the end or abort it");
      return refuse("an MDI command is moving the machine");
    case JobVerb::home:
      if (at_rest) return to(S::homing);
      if (active) return refuse("a job is active: home only between jobs");
      if (s == S::homing) return refuse("the machine is homing already");
      return refuse("the machine is moving by hand: wait for the end or abort it");
    case JobVerb::mdi:
      if (at_rest) return to(S::mdi);
      if (active) return refuse("a job is active: MDI only between jobs");
      return refuse("the machine is moving by hand: wait for the end or abort it");
    case JobVerb::start:
      if (s == S::loaded) return to(S::running);
      if (s == S::idle) return refuse("no program is loaded");
      if (s == S::running) return refuse("the job is already running");
      if (s == S::paused) return refuse("the job is paused: resume it");
      if (manual) return refuse("the machine is moving by hand: wait for the end or abort it");
      return refuse("the job has ended: load a program again");
    case JobVerb::pause:
      if (s == S::running) return to(S::paused);
      if (s == S::paused) return refuse("the job is already paused");
      if (s == S::loaded) return refuse("the job has not been started");
      if (ended) return refuse("the job has ended");
      if (manual) return refuse("a jog or MDI is not paused: abort it");
      return refuse("no job is running");
    case JobVerb::resume:
      if (s == S::paused) return to(S::running);
      if (s == S::running) return refuse("the job is running, not paused");
      return refuse("no job is paused");
    case JobVerb::abort:
      if (active) return to(S::aborted);
      if (manual) return to(rest);
      if (ended) return refuse("the job has already ended");
      return refuse("no job is running");
    case JobVerb::override_feed:
    case JobVerb::optional_stop:
    case JobVerb::override_spindle:
      return to(s);
    case JobVerb::reset:
      if (active) return refuse("a job is active: abort it first");
      if (manual) return refuse("the machine is moving by hand: abort it first");
      if (s == S::idle) return refuse("already idle");
      return to(S::idle);
    case JobVerb::enable:
    case JobVerb::disable:
      if (active) return refuse("a job is active: abort it first");
      if (manual) return refuse("the machine is moving by hand: wait for the end or abort it");
      return to(s);
  }
  return refuse("unknown verb");
}

}  // namespace

std::string_view to_string(JobState state) {
  switch (state) {
    case JobState::idle: return "idle";
    case JobState::loaded: return "loaded";
    case JobState::running: return "running";
    case JobState::paused: return "paused";
    case JobState::done: return "done";
    case JobState::aborted: return "aborted";
    case JobState::fault: return "fault";
    case JobState::jogging: return "jogging";
    case JobState::mdi: return "mdi";
    case JobState::homing: return "homing";
  }
  return "?";
}

std::string_view to_string(JobVerb verb) {
  for (const auto& [v, name] : verb_names) {
    if (v == verb) return name;
  }
  return "?";
}

std::optional<JobVerb> parse_verb(std::string_view text) {
  for (const auto& [v, name] : verb_names) {
    if (name == text) return v;
  }
  return std::nullopt;
}

JobState JobStateMachine::rest() const { return program_loaded_ ? JobState::loaded : JobState::idle; }

std::string JobStateMachine::refusal(JobVerb verb) const {
  if (state_ == JobState::fault) {
    return verb == JobVerb::reset || verb == JobVerb::estop ? std::string{} : "in fault (" + fault_error_ + "): reset first";
  }
  const Transition t = transition(state_, verb, rest());
  return t.next ? std::string{} : std::string(t.refusal);
}

void JobStateMachine::accept(JobVerb verb) {
  if (std::string why = refusal(verb); !why.empty()) {
    throw std::logic_error("accepting " + std::string(to_string(verb)) + " in " + std::string(to_string(state_)) +
                           ": " + why);
  }
  if (verb == JobVerb::estop) {
    fault("e-stop");
    return;
  }
  if (state_ == JobState::fault) {
    fault_error_.clear();
    program_loaded_ = false;
    state_ = JobState::idle;
    return;
  }
  state_ = *transition(state_, verb, rest()).next;
  // A program stays loaded through jogs and MDI until it starts, another replaces it, or reset.
  if (verb == JobVerb::load) program_loaded_ = true;
  if (verb == JobVerb::start || verb == JobVerb::reset) program_loaded_ = false;
}

bool JobStateMachine::job_finished() {
  if (state_ == JobState::jogging || state_ == JobState::mdi || state_ == JobState::homing) {
    state_ = rest();
    return true;
  }
  if (state_ != JobState::running && state_ != JobState::paused) return false;
  state_ = JobState::done;
  return true;
}

bool JobStateMachine::program_stopped() {
  if (state_ != JobState::running) return false;
  state_ = JobState::paused;
  return true;
}

void JobStateMachine::fault(std::string error) {
  if (state_ != JobState::fault) fault_error_ = error.empty() ? "unspecified fault" : std::move(error);
  state_ = JobState::fault;
  program_loaded_ = false;
}

}  // namespace nurbsd::daemon
