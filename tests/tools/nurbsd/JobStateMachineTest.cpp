// The job state machine against the life cycle written out by hand: every state x every verb.
#include "tools/nurbsd/JobStateMachine.hpp"

#include <array>
#include <optional>
#include <stdexcept>

#include <gtest/gtest.h>

namespace nurbsd::daemon {
namespace {

using S = JobState;
using V = JobVerb;

constexpr std::array<S, 7> states{S::idle, S::loaded, S::running, S::paused, S::done, S::aborted, S::fault};
constexpr std::array<V, 7> verbs{V::load, V::start, V::pause, V::resume, V::abort, V::override_feed, V::reset};

// A machine brought into `target` through the public verbs only.
JobStateMachine machine_in(S target) {
  JobStateMachine m;
  auto go = [&m](V v) { m.accept(v); };
  switch (target) {
    case S::idle: break;
    case S::loaded: go(V::load); break;
    case S::running: go(V::load); go(V::start); break;
    case S::paused: go(V::load); go(V::start); go(V::pause); break;
    case S::done: go(V::load); go(V::start); m.job_finished(); break;
    case S::aborted: go(V::load); go(V::start); go(V::abort); break;
    case S::fault: go(V::load); m.fault("drive 1: following error"); break;
  }
  return m;
}

// The life cycle, written out: row = state, column = verb (load start pause resume
// abort override reset); nullopt = refused.
const std::optional<S> R = std::nullopt;
const std::array<std::array<std::optional<S>, 7>, 7> expected{{
    /* idle    */ {S::loaded, R, R, R, R, S::idle, R},
    /* loaded  */ {S::loaded, S::running, R, R, R, S::loaded, S::idle},
    /* running */ {R, R, S::paused, R, S::aborted, S::running, R},
    /* paused  */ {R, R, R, S::running, S::aborted, S::paused, R},
    /* done    */ {S::loaded, R, R, R, R, S::done, S::idle},
    /* aborted */ {S::loaded, R, R, R, R, S::aborted, S::idle},
    /* fault   */ {R, R, R, R, R, R, S::idle},
}};

TEST(JobStateMachine, StartsIdle) {
  JobStateMachine m;
  EXPECT_EQ(m.state(), S::idle);
  EXPECT_TRUE(m.fault_error().empty());
}

TEST(JobStateMachine, ReachesEveryStateItIsAskedFor) {
  for (S s : states) EXPECT_EQ(machine_in(s).state(), s) << to_string(s);
}

TEST(JobStateMachine, EveryVerbInEveryStateFollowsTheTable) {
  for (std::size_t row = 0; row < states.size(); ++row) {
    for (std::size_t col = 0; col < verbs.size(); ++col) {
      JobStateMachine m = machine_in(states[row]);
      const std::string why = m.refusal(verbs[col]);
      SCOPED_TRACE(std::string(to_string(states[row])) + " x " + std::string(to_string(verbs[col])));
      if (expected[row][col]) {
        EXPECT_EQ(why, "");
        m.accept(verbs[col]);
        EXPECT_EQ(m.state(), *expected[row][col]);
      } else {
        EXPECT_FALSE(why.empty());
        EXPECT_THROW(m.accept(verbs[col]), std::logic_error);
        EXPECT_EQ(m.state(), states[row]) << "a refused verb must not move the state";
      }
    }
  }
}

TEST(JobStateMachine, RefusalsSayWhy) {
  EXPECT_EQ(machine_in(S::idle).refusal(V::start), "no program is loaded");
  EXPECT_EQ(machine_in(S::running).refusal(V::load), "a job is active: abort it before loading another program");
  EXPECT_EQ(machine_in(S::paused).refusal(V::start), "the job is paused: resume it");
  EXPECT_EQ(machine_in(S::done).refusal(V::start), "the job has ended: load a program again");
  EXPECT_EQ(machine_in(S::idle).refusal(V::reset), "already idle");
  EXPECT_EQ(machine_in(S::fault).refusal(V::start), "in fault (drive 1: following error): reset first");
}

TEST(JobStateMachine, OnlyAnActiveJobFinishes) {
  for (S s : states) {
    JobStateMachine m = machine_in(s);
    const bool active = s == S::running || s == S::paused;
    EXPECT_EQ(m.job_finished(), active) << to_string(s);
    EXPECT_EQ(m.state(), active ? S::done : s) << to_string(s);
  }
}

TEST(JobStateMachine, FaultComesFromEveryStateAndOnlyResetLeavesIt) {
  for (S s : states) {
    JobStateMachine m = machine_in(s);
    m.fault("bus off");
    EXPECT_EQ(m.state(), S::fault) << to_string(s);
    EXPECT_FALSE(m.job_finished());
    EXPECT_EQ(m.state(), S::fault);
    m.accept(V::reset);
    EXPECT_EQ(m.state(), S::idle);
    EXPECT_EQ(m.fault_error(), "");
  }
}

TEST(JobStateMachine, FaultKeepsTheFirstError) {
  JobStateMachine m = machine_in(S::running);
  m.fault("drive 2: overcurrent");
  m.fault("bus off");
  EXPECT_EQ(m.fault_error(), "drive 2: overcurrent");
  JobStateMachine unnamed;
  unnamed.fault("");
  EXPECT_EQ(unnamed.fault_error(), "unspecified fault");
}

TEST(JobStateMachine, VerbsParseByTheirContractNamesOnly) {
  for (V v : verbs) EXPECT_EQ(parse_verb(to_string(v)), v);
  EXPECT_EQ(to_string(V::override_feed), "override");
  for (const char* other : {"", "LOAD", "Start", "stop", "override_feed", "load ", "homing"}) {
    EXPECT_EQ(parse_verb(other), std::nullopt) << other;
  }
}

TEST(JobStateMachine, StateNamesAreTheContractStrings) {
  const std::array<const char*, 7> names{"idle", "loaded", "running", "paused", "done", "aborted", "fault"};
  for (std::size_t i = 0; i < states.size(); ++i) EXPECT_EQ(to_string(states[i]), names[i]);
}

// A job standing at a program stop (M0, M1, M60, M6) is paused like a feed hold: resume goes on,
// abort ends it, an e-stop latches as from any state, and the stop of a job not running changes nothing.
TEST(JobStateMachine, AProgramStopPausesTheRunningJobOnly) {
  for (S s : states) {
    JobStateMachine m = machine_in(s);
    EXPECT_EQ(m.program_stopped(), s == S::running) << to_string(s);
    EXPECT_EQ(m.state(), s == S::running ? S::paused : s) << to_string(s);
  }
  JobStateMachine resumed = machine_in(S::running);
  resumed.program_stopped();
  resumed.accept(V::resume);
  EXPECT_EQ(resumed.state(), S::running);
  JobStateMachine aborted = machine_in(S::running);
  aborted.program_stopped();
  aborted.accept(V::abort);
  EXPECT_EQ(aborted.state(), S::aborted);
  JobStateMachine stopped = machine_in(S::running);
  stopped.program_stopped();
  EXPECT_EQ(stopped.refusal(V::estop), "");
  stopped.accept(V::estop);
  EXPECT_EQ(stopped.state(), S::fault);
  EXPECT_EQ(stopped.fault_error(), "e-stop");
  EXPECT_EQ(stopped.refusal(V::resume), "in fault (e-stop): reset first");
}

TEST(JobStateMachine, MachineCodeVerbsKeepTheState) {
  EXPECT_EQ(parse_verb("optional-stop"), V::optional_stop);
  EXPECT_EQ(parse_verb("spindle-override"), V::override_spindle);
  for (S s : {S::idle, S::loaded, S::running, S::paused, S::done, S::aborted}) {
    for (V v : {V::optional_stop, V::override_spindle}) {
      JobStateMachine m = machine_in(s);
      m.accept(v);
      EXPECT_EQ(m.state(), s) << to_string(s) << " x " << to_string(v);
    }
  }
}

}  // namespace
}  // namespace nurbsd::daemon
