// The operator's verbs in the job state machine, and their arguments (jog, MDI) as the daemon parses
// them, before any machine is involved.
#include <gtest/gtest.h>

#include <cmath>

#include "tools/nurbsd/JobStateMachine.hpp"
#include "tools/nurbsd/JogCommand.hpp"
#include "tools/nurbsd/MdiSession.hpp"

namespace nurbsd::daemon {
namespace {

using S = JobState;
using V = JobVerb;

TEST(OperatorStates, EStopFaultsEveryStateAndOnlyResetLeavesIt) {
  const std::vector<std::vector<V>> paths{{}, {V::load}, {V::load, V::start}, {V::load, V::start, V::pause},
                                          {V::load, V::start, V::abort}, {V::jog}, {V::mdi}};
  for (const auto& path : paths) {
    JobStateMachine m;
    for (V v : path) m.accept(v);
    ASSERT_EQ(m.refusal(V::estop), "");
    m.accept(V::estop);
    EXPECT_EQ(m.state(), S::fault);
    EXPECT_EQ(m.fault_error(), "e-stop");
    for (V v : {V::load, V::start, V::jog, V::mdi, V::resume}) EXPECT_FALSE(m.refusal(v).empty());
    EXPECT_EQ(m.refusal(V::estop), "") << "an e-stop is never refused";
    m.accept(V::reset);
    EXPECT_EQ(m.state(), S::idle);
  }
  // A fault that came first keeps its error through an e-stop.
  JobStateMachine m;
  m.fault("node 2: heartbeat lost");
  m.accept(V::estop);
  EXPECT_EQ(m.fault_error(), "node 2: heartbeat lost");
}

TEST(OperatorStates, JogsAndMdiRunBetweenJobsAndReturnWhereTheyCameFrom) {
  JobStateMachine m;
  m.accept(V::jog);
  EXPECT_EQ(m.state(), S::jogging);
  EXPECT_EQ(m.refusal(V::jog), "") << "the keep-alive of a continuous jog";
  EXPECT_FALSE(m.refusal(V::start).empty());
  EXPECT_FALSE(m.refusal(V::mdi).empty());
  EXPECT_FALSE(m.refusal(V::load).empty());
  EXPECT_TRUE(m.job_finished());
  EXPECT_EQ(m.state(), S::idle);
  // A loaded program waits through a jog and an MDI for its start.
  m.accept(V::load);
  m.accept(V::mdi);
  EXPECT_EQ(m.state(), S::mdi);
  EXPECT_FALSE(m.refusal(V::pause).empty());
  m.accept(V::abort);
  EXPECT_EQ(m.state(), S::loaded);
  m.accept(V::jog);
  m.job_finished();
  EXPECT_EQ(m.state(), S::loaded);
  m.accept(V::start);
  EXPECT_EQ(m.refusal(V::jog), "a job is active: jog only between jobs");
  EXPECT_EQ(m.refusal(V::mdi), "a job is active: MDI only between jobs");
  m.job_finished();
  m.accept(V::jog);
  m.job_finished();
  EXPECT_EQ(m.state(), S::idle) << "a finished program is not loaded any more";
}

TEST(OperatorStates, HomingRunsBetweenJobsAndReturnsWhereItCameFrom) {
  JobStateMachine m;
  m.accept(V::load);
  ASSERT_EQ(m.refusal(V::home), "");
  m.accept(V::home);
  EXPECT_EQ(m.state(), S::homing);
  EXPECT_EQ(m.refusal(V::home), "the machine is homing already");
  EXPECT_EQ(m.refusal(V::jog), "the machine is homing: wait for the end or abort it");
  for (V v : {V::start, V::mdi, V::load, V::reset, V::pause}) EXPECT_FALSE(m.refusal(v).empty());
  EXPECT_TRUE(m.job_finished());
  EXPECT_EQ(m.state(), S::loaded) << "the program stays loaded through homing";
  m.accept(V::home);
  m.accept(V::abort);
  EXPECT_EQ(m.state(), S::loaded);
  m.accept(V::start);
  EXPECT_EQ(m.refusal(V::home), "a job is active: home only between jobs");
  m.accept(V::estop);
  EXPECT_FALSE(m.refusal(V::home).empty());
  EXPECT_EQ(parse_verb("home"), V::home);
  EXPECT_EQ(to_string(S::homing), "homing");
}

TEST(OperatorArguments, JogSyntaxAndNumbers) {
  const auto c = parse_jog("X -25.5");
  ASSERT_TRUE(c.command) << c.error;
  EXPECT_EQ(c.command->axis, "X");
  EXPECT_DOUBLE_EQ(c.command->speed, -25.5);
  EXPECT_TRUE(c.command->continuous());
  const auto i = parse_jog("tool Z 50 -10");
  ASSERT_TRUE(i.command) << i.error;
  EXPECT_EQ(i.command->frame, JogCommand::Frame::tool);
  EXPECT_DOUBLE_EQ(i.command->speed, 50.0);
  EXPECT_DOUBLE_EQ(*i.command->distance, -10.0);
  for (const char* bad : {"", "X", "X 10 5 1", "X ten", "X 0", "X nan", "X inf", "X 10 -nan", "X 10 0", "X 1e999"})
    EXPECT_FALSE(parse_jog(bad).command) << bad;
  EXPECT_NE(parse_jog("X nan").error.find("finite"), std::string::npos);
}

TEST(OperatorArguments, MdiCarriesTheModalStateOfGcode) {
  MdiSession s(false);
  EXPECT_EQ(mdi_lines(" G1 X1 |  | G0 Y2 "), (std::vector<std::string>{"G1 X1", "G0 Y2"}));
  s.accept("G20 G91 G1 X1 F30 | G18 (comment G17) G55 | G43 H2 | G64 P0.01");
  EXPECT_EQ(s.modal_text(), "G20 G91 G18 G55 G43 H2 G64 P0.01 G1 F30");
  s.accept("g21 g90 g61 g49 f600.5");
  EXPECT_EQ(s.modal_text(), "G21 G90 G18 G55 G49 G61 G1 F600.5");
  const auto p = s.program("G1 X10 | G1 Y5");
  EXPECT_EQ(p.program.text, "G21 G90 G18 G55 G49 G61 G1 F600.5\nG1 X10\nG1 Y5\n");
  // Errors come back in the operator's own line numbers.
  EXPECT_EQ(s.locate("mdi:3:7: error: word Q is not used"), "mdi:2:7: error: word Q is not used");
  EXPECT_FALSE(s.program(" | ").error.empty());
  // Cutter compensation is seen, not carried: an MDI command, as any program, ends it.
  EXPECT_FALSE(s.cutter_comp_on());
  s.accept("G41 D1 G1 X5");
  EXPECT_TRUE(s.cutter_comp_on());
  EXPECT_EQ(s.modal_text(), "G21 G90 G18 G55 G49 G61 G1 F600.5");
  s.accept("G40");
  EXPECT_FALSE(s.cutter_comp_on());
}

TEST(OperatorArguments, MdiCarriesTheSystemVariablesOfKrl) {
  MdiSession s(true);
  s.accept("$VEL.CP = 0.2 | LIN {X 10}");
  s.accept("$vel.cp = 0.1 | $APO.CDIS = 2 ; blend");
  EXPECT_EQ(s.modal_text(), "$vel.cp = 0.1\n$APO.CDIS = 2");
  const auto p = s.program("LIN {X 20}");
  EXPECT_EQ(p.program.name, "mdi.src");
  EXPECT_EQ(p.program.text, "DEF mdi()\n$vel.cp = 0.1\n$APO.CDIS = 2\nLIN {X 20}\nEND\n");
  EXPECT_EQ(s.locate("mdi.src:4:1: error: x"), "mdi.src:1:1: error: x");
}

}  // namespace
}  // namespace nurbsd::daemon
