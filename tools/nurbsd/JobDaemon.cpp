#include "tools/nurbsd/JobDaemon.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <sstream>

#include "tools/nurbsd/FeedOverride.hpp"
#include "tools/nurbsd/SpindleOverride.hpp"

namespace nurbsd::daemon {

namespace {

bool takes_argument(JobVerb verb) {
  return verb == JobVerb::load || verb == JobVerb::override_feed || verb == JobVerb::jog || verb == JobVerb::mdi ||
         verb == JobVerb::optional_stop || verb == JobVerb::override_spindle;
}
// `start LINE [check]`: run from a line (check: validate and describe only); `home [AXIS]`.
bool may_take_argument(JobVerb verb) { return verb == JobVerb::start || verb == JobVerb::home; }

struct StartAt {
  int line = 0;
  bool check = false;
  std::string error;
};

StartAt parse_start_at(const std::string& argument) {
  std::istringstream in(argument);
  StartAt s;
  std::string extra;
  if (!(in >> s.line) || s.line < 1) return {0, false, "start: expected a line number >= 1, got '" + argument + "'"};
  if (in >> extra) {
    if (extra != "check") return {0, false, "start: after the line only 'check' may follow, got '" + extra + "'"};
    s.check = true;
  }
  if (in >> extra) return {0, false, "start: expected LINE [check], got '" + argument + "'"};
  return s;
}

}  // namespace

JobDaemon::JobDaemon(std::string machine, ProgramPath programs, JobExecutor& executor)
    : machine_(std::move(machine)), programs_(std::move(programs)), executor_(executor) {}

hal::Verdict JobDaemon::handle(const hal::CommandSample& command) {
  const std::optional<JobVerb> verb = parse_verb(command.verb);
  hal::Verdict verdict;
  if (!verb) {
    verdict = {false, "unknown verb '" + command.verb +
                          "' (expected load, start, pause, resume, abort, override, reset, enable, disable, estop, "
                          "jog, mdi, home, optional-stop, spindle-override)"};
  } else if (!may_take_argument(*verb) && takes_argument(*verb) != !command.argument.empty()) {
    verdict = {false, command.verb + (takes_argument(*verb) ? " needs an argument" : " takes no argument")};
  } else if (*verb == JobVerb::start && !command.argument.empty() && !parse_start_at(command.argument).error.empty()) {
    verdict = {false, parse_start_at(command.argument).error};
  } else if (std::string why = job_.refusal(*verb); !why.empty()) {
    verdict = {false, command.verb + " refused in state " + std::string(to_string(job_.state())) + ": " + why};
  } else {
    verdict = decide(*verb, command);
  }
  if (verdict.accepted) {
    spdlog::info("command {} from {} ('{}'): {} '{}': accepted: {}", command.id, command.sender, command.client,
                 command.verb, command.argument, verdict.message);
  } else {
    spdlog::warn("command {} from {} ('{}'): {} '{}': refused: {}", command.id, command.sender, command.client,
                 command.verb, command.argument, verdict.message);
  }
  return verdict;
}

hal::Verdict JobDaemon::decide(JobVerb verb, const hal::CommandSample& command) {
  switch (verb) {
    case JobVerb::load: {
      ProgramRead read = programs_.read(command.argument);
      if (!read.error.empty()) return {false, read.error};
      const ExecutorResult loaded = executor_.load(read.program);
      if (loaded.ok) program_ = read.program.name;
      return act(verb, loaded);
    }
    case JobVerb::override_feed: {
      const FeedOverride factor = FeedOverride::parse(command.argument);
      if (!factor.error.empty()) return {false, factor.error};
      const ExecutorResult set = executor_.set_feed_override(factor.factor);
      if (!set.ok) return {false, set.message};
      feed_override_ = factor.factor;
      return {true, fmt::format("feed override x{:.2f}, state {}", factor.factor, to_string(job_.state()))};
    }
    case JobVerb::optional_stop: {
      if (command.argument != "on" && command.argument != "off")
        return {false, "optional-stop takes on or off, not '" + command.argument + "'"};
      const ExecutorResult set = executor_.set_optional_stop(command.argument == "on");
      if (!set.ok) return {false, set.message};
      return {true, "optional stop " + command.argument + " (M1 " + (command.argument == "on" ? "stops" : "goes on") + ")"};
    }
    case JobVerb::override_spindle: {
      const SpindleOverride factor = SpindleOverride::parse(command.argument);
      if (!factor.error.empty()) return {false, factor.error};
      const ExecutorResult set = executor_.set_spindle_override(factor.factor);
      if (!set.ok) return {false, set.message};
      return {true, fmt::format("spindle override {:.0f} %, state {}", 100 * factor.factor, to_string(job_.state()))};
    }
    case JobVerb::estop: {
      // Acts whatever the state; the executor's stop needs no planning and cannot be refused.
      const ExecutorResult stopped = executor_.emergency_stop();
      job_.accept(verb);
      return {true, stopped.ok ? "e-stop: every drive to quick stop; fault until reset"
                               : "e-stop latched (" + stopped.message + "); fault until reset"};
    }
    case JobVerb::jog: {
      const bool keep_alive = job_.state() == JobState::jogging;
      const ExecutorResult jogged = executor_.jog(command.argument);
      if (!jogged.ok) return {false, jogged.message};
      if (!keep_alive) job_.accept(verb);
      return {true, jogged.message.empty() ? "now " + std::string(to_string(job_.state())) : jogged.message};
    }
    case JobVerb::mdi: return act(verb, executor_.mdi(command.argument));
    case JobVerb::home: return act(verb, executor_.home(command.argument));
    case JobVerb::start: {
      if (command.argument.empty()) {
        const ExecutorResult started = executor_.start();
        if (started.ok) notice_.clear();
        return act(verb, started);
      }
      const StartAt at = parse_start_at(command.argument);
      if (!at.error.empty()) return {false, at.error};
      const ExecutorResult started = executor_.start_at(at.line, at.check);
      if (!started.ok || at.check) return {started.ok, started.message};
      notice_.clear();
      job_.accept(verb);
      return {true, started.message + "; now " + std::string(to_string(job_.state()))};
    }
    case JobVerb::enable: {
      const ExecutorResult enabled = executor_.enable();
      if (!enabled.ok) return {false, enabled.message};
      notice_.clear();
      return {true, fmt::format("drives enabled, state {}", to_string(job_.state()))};
    }
    case JobVerb::disable: {
      const ExecutorResult disabled = executor_.disable();
      if (!disabled.ok) return {false, disabled.message};
      return {true, fmt::format("drives disabled, state {}", to_string(job_.state()))};
    }
    case JobVerb::pause: return act(verb, executor_.pause());
    case JobVerb::resume: return act(verb, executor_.resume());
    case JobVerb::abort: return act(verb, executor_.abort());
    case JobVerb::reset: {
      const ExecutorResult reset = executor_.reset();
      if (reset.ok) {
        program_.clear();
        snapshot_ = {};
      }
      return act(verb, reset);
    }
  }
  return {false, "unknown verb"};
}

hal::Verdict JobDaemon::act(JobVerb verb, const ExecutorResult& result) {
  if (!result.ok) return {false, result.message};
  job_.accept(verb);
  return {true, "now " + std::string(to_string(job_.state())) + (result.message.empty() ? "" : ": " + result.message)};
}

bool JobDaemon::poll() {
  const JobState before = job_.state();
  executor_.poll(snapshot_);
  if (!snapshot_.fault.empty() && job_.state() != JobState::fault) {
    spdlog::error("fault: {}", snapshot_.fault);
    job_.fault(snapshot_.fault);
  } else if (snapshot_.finished && job_.job_finished()) {
    spdlog::info("job '{}' done", program_);
  } else if (snapshot_.stop_needs_resume && job_.program_stopped()) {
    spdlog::info("job '{}' stands at {}: resume goes on", program_, snapshot_.stop);
  }
  return job_.state() != before;
}

void JobDaemon::shutdown() {
  const JobState s = job_.state();
  if (s == JobState::running || s == JobState::paused || s == JobState::jogging || s == JobState::mdi ||
      s == JobState::homing) {
    spdlog::info("stopping: aborting job '{}'", program_);
    const ExecutorResult aborted = executor_.abort();
    if (aborted.ok) {
      job_.accept(JobVerb::abort);
    } else {
      spdlog::error("stopping: abort failed: {}", aborted.message);
    }
  }
  executor_.shutdown();
  spdlog::info("stopped");
}

hal::StatusSample JobDaemon::status() const {
  hal::StatusSample s;
  s.machine = machine_;
  s.state = std::string(to_string(job_.state()));
  s.program = program_;
  s.line = snapshot_.line;
  s.progress = snapshot_.progress;
  s.position = snapshot_.position;
  s.joints = snapshot_.joints;
  s.feed_mm_s = snapshot_.feed_mm_s;
  s.feed_override = feed_override_;
  s.cycles = snapshot_.cycles;
  s.overruns = snapshot_.overruns;
  s.max_cycle_us = snapshot_.max_cycle_us;
  s.error = job_.state() == JobState::fault ? job_.fault_error() : notice_;
  s.homed = snapshot_.homed;
  s.not_homed = snapshot_.not_homed;
  s.stop = snapshot_.stop;
  s.spindle_commanded_rpm = snapshot_.spindle_commanded_rpm;
  s.spindle_actual_rpm = snapshot_.spindle_actual_rpm;
  s.spindle_direction = snapshot_.spindle_direction;
  s.spindle_at_speed = snapshot_.spindle_at_speed;
  s.spindle_override = snapshot_.spindle_override;
  s.mist = snapshot_.mist;
  s.flood = snapshot_.flood;
  s.outputs = snapshot_.outputs;
  s.optional_stop = snapshot_.optional_stop;
  s.tool = snapshot_.tool;
  return s;
}

}  // namespace nurbsd::daemon
