#include "tools/nurbsd/FeedOverride.hpp"

#include <gtest/gtest.h>

namespace nurbsd::daemon {
namespace {

TEST(FeedOverride, AcceptsFactorsFromZeroToTwo) {
  for (const auto& [text, value] : std::initializer_list<std::pair<const char*, double>>{
           {"0", 0.0}, {"0.5", 0.5}, {"1", 1.0}, {"1.25", 1.25}, {"2", 2.0}, {"2.0", 2.0}, {".75", 0.75}}) {
    const FeedOverride f = FeedOverride::parse(text);
    EXPECT_EQ(f.error, "") << text;
    EXPECT_DOUBLE_EQ(f.factor, value) << text;
  }
}

TEST(FeedOverride, RefusesOutOfRange) {
  for (const char* text : {"2.0001", "3", "-0.1", "-1", "100"}) {
    const FeedOverride f = FeedOverride::parse(text);
    EXPECT_NE(f.error.find("outside 0 to 2"), std::string::npos) << text << ": " << f.error;
  }
}

TEST(FeedOverride, RefusesWhatIsNotAPlainNumber) {
  for (const char* text : {"", "fast", "1.5x", " 1", "1 ", "nan", "inf", "1e0", "0x1", "1,5", "+1"}) {
    const FeedOverride f = FeedOverride::parse(text);
    EXPECT_NE(f.error.find("is not a number"), std::string::npos) << "'" << text << "': " << f.error;
  }
}

}  // namespace
}  // namespace nurbsd::daemon
