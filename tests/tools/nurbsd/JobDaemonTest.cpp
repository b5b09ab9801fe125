// The daemon's command decisions, in process, with the scripted stand-in executor.
#include "tools/nurbsd/JobDaemon.hpp"

#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "tests/integration/ScriptedJobExecutor.hpp"
#include "tests/tools/nurbsd/TempDirectory.hpp"

namespace nurbsd::daemon {
namespace {

using namespace std::chrono_literals;

class JobDaemonTest : public ::testing::Test {
 protected:
  // Runs before the daemon is made: its program directory must exist.
  static std::filesystem::path write_programs(const test::TempDirectory& temp) {
    temp.write("programs/square.ngc", "G1 X10\nG1 Y10\n\nG1 X0\nG1 Y0\n");
    temp.write("programs/empty.ngc", "\n  \n");
    temp.write("programs/binary.ngc", "G1 X1\nG1 \x01\x02 Y2\n");
    temp.write("programs/faulty.ngc", "G1 X1\n(scripted-fault: drive 2 following error)\nG1 X2\n");
    temp.write("outside.ngc", "G1 X1\n");
    return temp.path() / "programs";
  }

  hal::Verdict send(const std::string& verb, const std::string& argument = "") {
    return daemon_.handle({"mill", ++id_, verb, argument, "test"});
  }
  // Polls until the daemon leaves `state` (the scripted job advances in real time).
  void poll_while(JobState state) {
    for (int i = 0; i < 5000 && daemon_.state() == state; ++i) {
      daemon_.poll();
      std::this_thread::sleep_for(1ms);
    }
  }
  void expect_refused(const std::string& verb, const std::string& argument, const std::string& why) {
    const JobState before = daemon_.state();
    const hal::Verdict v = send(verb, argument);
    EXPECT_FALSE(v.accepted) << verb << " " << argument;
    EXPECT_NE(v.message.find(why), std::string::npos) << verb << " " << argument << ": " << v.message;
    EXPECT_EQ(daemon_.state(), before);
  }

  test::TempDirectory temp_;
  test::ScriptedJobExecutor executor_{2ms};
  JobDaemon daemon_{"mill", ProgramPath(write_programs(temp_)), executor_};
  std::uint64_t id_ = 0;
};

TEST_F(JobDaemonTest, RunsAJobToTheEnd) {
  EXPECT_TRUE(send("load", "square.ngc").accepted);
  EXPECT_EQ(daemon_.status().state, "loaded");
  EXPECT_EQ(daemon_.status().program, "square.ngc");
  const hal::Verdict started = send("start");
  EXPECT_TRUE(started.accepted);
  EXPECT_EQ(started.message, "now running");
  poll_while(JobState::running);
  const hal::StatusSample s = daemon_.status();
  EXPECT_EQ(s.state, "done");
  EXPECT_DOUBLE_EQ(s.progress, 1.0);
  EXPECT_EQ(s.line, 5);  // the last non-blank line
  EXPECT_EQ(s.machine, "mill");
  EXPECT_EQ(s.error, "");
}

TEST_F(JobDaemonTest, PausesResumesOverridesAndAborts) {
  ASSERT_TRUE(send("load", "square.ngc").accepted);
  EXPECT_EQ(send("override", "0.5").message, "feed override x0.50, state loaded");
  EXPECT_DOUBLE_EQ(daemon_.status().feed_override, 0.5);
  ASSERT_TRUE(send("start").accepted);
  ASSERT_TRUE(send("pause").accepted);
  EXPECT_EQ(daemon_.status().state, "paused");
  ASSERT_TRUE(send("resume").accepted);
  ASSERT_TRUE(send("abort").accepted);
  EXPECT_EQ(daemon_.status().state, "aborted");
  EXPECT_TRUE(send("load", "square.ngc").accepted) << "a new job may follow an aborted one";
}

TEST_F(JobDaemonTest, RefusesEveryClassOfBadCommandWithTheReason) {
  expect_refused("start", "", "start refused in state idle: no program is loaded");
  expect_refused("launch", "", "unknown verb 'launch'");
  expect_refused("load", "missing.ngc", "No such file or directory");
  expect_refused("load", "../outside.ngc", "'..' is refused");
  expect_refused("load", (temp_.path() / "outside.ngc").string(), "absolute paths are refused");
  expect_refused("load", "empty.ngc", "empty.ngc: empty program");
  expect_refused("load", "binary.ngc", "binary.ngc:2:4: control character 0x01");
  expect_refused("override", "2.5", "outside 0 to 2");
  expect_refused("override", "fast", "is not a number");
  expect_refused("start", "now", "start: expected a line number");
  ASSERT_TRUE(send("load", "square.ngc").accepted);
  ASSERT_TRUE(send("start").accepted);
  expect_refused("load", "square.ngc", "load refused in state running: a job is active");
  expect_refused("resume", "", "the job is running, not paused");
  EXPECT_EQ(daemon_.status().program, "square.ngc");
}

TEST_F(JobDaemonTest, AFaultStopsTheJobAndOnlyResetLeavesIt) {
  ASSERT_TRUE(send("load", "faulty.ngc").accepted);
  ASSERT_TRUE(send("start").accepted);
  poll_while(JobState::running);
  ASSERT_EQ(daemon_.state(), JobState::fault);
  EXPECT_EQ(daemon_.status().error, "line 2: drive 2 following error");
  EXPECT_EQ(daemon_.status().line, 2);
  expect_refused("start", "", "in fault (line 2: drive 2 following error): reset first");
  expect_refused("load", "square.ngc", "reset first");
  expect_refused("override", "1", "reset first");
  const hal::Verdict reset = send("reset");
  EXPECT_TRUE(reset.accepted);
  EXPECT_EQ(reset.message, "now idle");
  EXPECT_EQ(daemon_.status().error, "");
  EXPECT_EQ(daemon_.status().program, "");
}

TEST_F(JobDaemonTest, ShutdownAbortsAnActiveJob) {
  ASSERT_TRUE(send("load", "square.ngc").accepted);
  ASSERT_TRUE(send("start").accepted);
  daemon_.shutdown();
  EXPECT_EQ(daemon_.state(), JobState::aborted);
}

}  // namespace
}  // namespace nurbsd::daemon
