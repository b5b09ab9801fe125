// CommandAdmission on its own, against hand-computed expectations: lifetimes, the repeat window,
// the token bucket and its exemption for what stops motion, and the bounded sender table.
#include <gtest/gtest.h>

#include "hal/dds/CommandAdmission.hpp"

namespace nurbsd::hal {
namespace {

using namespace std::chrono_literals;
using Clock = CommandAdmission::Clock;

CommandSample command(std::uint64_t id, std::string verb = "override", std::uint32_t lifetime_ms = 0) {
  return {"mill", id, std::move(verb), "1", "me", lifetime_ms, {}};
}

const Clock::time_point t0 = Clock::time_point(std::chrono::hours(24 * 365 * 50));

TEST(CommandAdmission, AFreshCommandIsAdmittedAnOldOneIsStale) {
  CommandAdmission admission;
  EXPECT_EQ(admission.admit("a", command(1, "start", 2000), t0, t0 + 1999ms), Admission::admit);
  EXPECT_EQ(admission.admit("a", command(2, "start", 2000), t0, t0 + 2001ms), Admission::stale);
  // lifetime 0: the daemon's default (5 s); a lifetime beyond the maximum (30 s) is cut to it
  EXPECT_EQ(admission.admit("a", command(3), t0, t0 + 4900ms), Admission::admit);
  EXPECT_EQ(admission.admit("a", command(4), t0, t0 + 5100ms), Admission::stale);
  EXPECT_EQ(admission.admit("a", command(5, "start", 600000), t0, t0 + 31s), Admission::stale);
  // written "in the future" by more than the clock skew allowed
  EXPECT_EQ(admission.admit("a", command(6), t0 + 1s, t0), Admission::stale);
  EXPECT_EQ(admission.admit("a", command(7), t0 + 400ms, t0), Admission::admit);
}

TEST(CommandAdmission, ARepeatedIdOfTheSameSenderIsADuplicate) {
  CommandAdmission admission;
  EXPECT_EQ(admission.admit("a", command(1), t0, t0), Admission::admit);
  EXPECT_EQ(admission.admit("a", command(1), t0, t0 + 1ms), Admission::duplicate);
  EXPECT_EQ(admission.admit("b", command(1), t0, t0 + 1ms), Admission::admit);  // another sender's id 1
}

TEST(CommandAdmission, TheRepeatWindowIsBounded) {
  AdmissionLimits limits;
  limits.ids_per_sender = 3;
  limits.burst = limits.commands_per_second = 1e9;
  CommandAdmission admission(limits);
  for (std::uint64_t id = 1; id <= 4; ++id) EXPECT_EQ(admission.admit("a", command(id), t0, t0), Admission::admit);
  EXPECT_EQ(admission.admit("a", command(1), t0, t0), Admission::admit);  // fell out of the window
  EXPECT_EQ(admission.admit("a", command(4), t0, t0), Admission::duplicate);
}

TEST(CommandAdmission, ABurstBeyondTheRateIsLimitedButAbortAndPausePass) {
  AdmissionLimits limits;
  limits.burst = 5;
  limits.commands_per_second = 10;
  CommandAdmission admission(limits);
  std::uint64_t id = 0;
  for (int i = 0; i < 5; ++i) EXPECT_EQ(admission.admit("a", command(++id), t0, t0), Admission::admit);
  EXPECT_EQ(admission.admit("a", command(++id), t0, t0), Admission::rate_limited);
  EXPECT_EQ(admission.admit("a", command(++id, "abort"), t0, t0), Admission::admit);
  EXPECT_EQ(admission.admit("a", command(++id, "pause"), t0, t0), Admission::admit);
  EXPECT_EQ(admission.admit("b", command(++id), t0, t0), Admission::admit);  // the rate is per sender
  // 10 per second: after 100 ms one more token
  EXPECT_EQ(admission.admit("a", command(++id), t0, t0 + 100ms), Admission::admit);
  EXPECT_EQ(admission.admit("a", command(++id), t0, t0 + 100ms), Admission::rate_limited);
}

TEST(CommandAdmission, TheSenderTableIsBounded) {
  AdmissionLimits limits;
  limits.senders = 4;
  CommandAdmission admission(limits);
  for (int s = 0; s < 100; ++s) admission.admit("sender " + std::to_string(s), command(1), t0, t0);
  EXPECT_EQ(admission.senders_remembered(), 4u);
}

}  // namespace
}  // namespace nurbsd::hal
