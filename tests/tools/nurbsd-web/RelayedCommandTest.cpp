#include "tools/nurbsd-web/RelayedCommand.hpp"

#include <string>

#include <gtest/gtest.h>

namespace nurbsd::web {
namespace {

TEST(RelayedCommand, MdiLinesAreJoinedAsTheDaemonSplitsThem) {
  const RelayedCommand c = relayed_command("mdi", "G1 X10 F600\r\nG1\tY5\n");
  EXPECT_EQ(c.error, "");
  EXPECT_EQ(c.argument, "G1 X10 F600 |G1 Y5|");
}

TEST(RelayedCommand, MdiRefusalsSayWhereAndWhy) {
  EXPECT_EQ(relayed_command("mdi", "  \n \n").error, "mdi: no line to run (the text is empty)");
  EXPECT_EQ(relayed_command("mdi", "G1 X1\nG1 \x01X2").error, "mdi:2:4: control character 0x01 in the MDI text");
  const RelayedCommand big = relayed_command("mdi", std::string(1025, 'X'));
  EXPECT_NE(big.error.find("1025 characters: a command carries at most 1024"), std::string::npos) << big.error;
  EXPECT_EQ(relayed_command("mdi", std::string(1024, 'X')).error, "");
}

TEST(RelayedCommand, JogsByADistanceOnlyAsCommands) {
  EXPECT_EQ(relayed_command("jog", "X 20 -5").error, "");
  EXPECT_EQ(relayed_command("jog", "tool Z 20 5").argument, "tool Z 20 5");
  EXPECT_NE(relayed_command("jog", "X 20").error.find("needs its dead-man"), std::string::npos);
  EXPECT_NE(relayed_command("jog", "X inf 5").error.find("finite"), std::string::npos);
  EXPECT_NE(relayed_command("jog", "X").error.find("expected [base|tool] AXIS SPEED [DISTANCE]"), std::string::npos);
  // The axis is the daemon's to judge: it knows the machine.
  EXPECT_EQ(relayed_command("jog", "Q 20 5").error, "");
}

TEST(RelayedCommand, HeldJogsAreContinuousOnly) {
  EXPECT_EQ(jog_refusal("X -20", JogKind::continuous), "");
  EXPECT_NE(jog_refusal("X 20 5", JogKind::continuous).find("a jog by a distance"), std::string::npos);
  EXPECT_NE(jog_refusal("X 1 " + std::string(1100, '0') + "1", JogKind::continuous).find("at most 1024"),
            std::string::npos);
}

TEST(RelayedCommand, HomeOptionalStopAndSpindleOverrideKeepTheirShape) {
  EXPECT_EQ(relayed_command("home", "").error, "");
  EXPECT_EQ(relayed_command("home", "joint_a3").argument, "joint_a3");
  EXPECT_EQ(relayed_command("home", "X;rm").error,
            "home: 'X;rm' is not an axis or joint name (up to 64 letters, digits, '_' or '-'; nothing: every joint)");
  EXPECT_NE(relayed_command("home", std::string(65, 'X')).error.find("is not an axis or joint name"), std::string::npos);
  EXPECT_EQ(relayed_command("optional-stop", "off").argument, "off");
  EXPECT_EQ(relayed_command("optional-stop", "maybe").error, "optional-stop takes on or off, not 'maybe'");
  EXPECT_EQ(relayed_command("optional-stop", "").error, "optional-stop takes on or off, not ''");
  EXPECT_EQ(relayed_command("spindle-override", "80").argument, "80");
  EXPECT_EQ(relayed_command("spindle-override", "120%").error, "");
  EXPECT_EQ(relayed_command("spindle-override", "200").error, "spindle override 200 % is outside 50 to 120 %");
  EXPECT_NE(relayed_command("spindle-override", "nan").error.find("is not a number"), std::string::npos);
  // Which joints exist is the daemon's to judge.
  EXPECT_EQ(relayed_command("home", "Q").error, "");
}

TEST(RelayedCommand, UnknownVerbsAndTheVerbsThatLetAHeldJogGo) {
  EXPECT_NE(relayed_command("selfdestruct", "").error.find("unknown verb 'selfdestruct'"), std::string::npos);
  for (const char* verb : {"load", "start", "pause", "resume", "abort", "reset", "override", "enable", "disable", "estop"})
    EXPECT_EQ(relayed_command(verb, "").error, "") << verb;
  for (const char* verb : {"estop", "abort", "pause", "disable", "reset", "home"}) EXPECT_TRUE(stops_jog(verb)) << verb;
  for (const char* verb : {"jog", "mdi", "override", "start"}) EXPECT_FALSE(stops_jog(verb)) << verb;
}

}  // namespace
}  // namespace nurbsd::web
