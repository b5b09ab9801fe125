#include "hal/dds/SampleCheck.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace nurbsd::hal {
namespace {

TEST(SampleCheck, TextWithinItsBoundIsFine) {
  EXPECT_EQ(text_problem("verb", "override", 16), "");
  EXPECT_EQ(text_problem("verb", "", 16), "");
  EXPECT_EQ(text_problem("verb", std::string(16, 'v').c_str(), 16), "");
  EXPECT_EQ(text_problem("argument", "programs/ä.ngc", 64), "") << "UTF-8 is not a control character";
}

TEST(SampleCheck, TextOverItsBoundOrWithControlCharactersIsRefused) {
  EXPECT_EQ(text_problem("verb", std::string(17, 'v').c_str(), 16), "verb is longer than 16 bytes");
  EXPECT_EQ(text_problem("client", "a\tb", 16), "client holds control character 0x09 at byte 1");
  EXPECT_EQ(text_problem("client", "ab\x7f", 16), "client holds control character 0x7f at byte 2");
  EXPECT_EQ(text_problem("client", nullptr, 16), "client is missing");
}

TEST(SampleCheck, CommandFieldsHaveTheirOwnBounds) {
  CommandSample c{"mill", 1, "load", std::string(SampleLimits::argument_chars, 'a'), "me", 0, {}};
  EXPECT_EQ(command_problem(c), "");
  c.argument.push_back('a');
  EXPECT_EQ(command_problem(c), "argument is longer than 1024 bytes");
  c = {std::string(65, 'm'), 1, "load", "", "me", 0, {}};
  EXPECT_EQ(command_problem(c), "machine is longer than 64 bytes");
}

TEST(SampleCheck, StatusNumbersMustBeFinite) {
  StatusSample s;
  s.machine = "mill";
  EXPECT_EQ(status_problem(s), "");
  s.position[2] = -INFINITY;
  EXPECT_EQ(status_problem(s), "position[2] is not a finite number");
  s.position[2] = 0.0;
  s.joints.assign(SampleLimits::joints + 1, 0.0);
  EXPECT_EQ(status_problem(s), "more than 32 joints");
}

TEST(SampleCheck, PrintableTextFlattensAndCuts) {
  EXPECT_EQ(printable_text("a\nb\r\x1b", 10), "a b  ");
  EXPECT_EQ(printable_text("abcdef", 3), "abc");
}

}  // namespace
}  // namespace nurbsd::hal
