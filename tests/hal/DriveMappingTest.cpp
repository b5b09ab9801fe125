// Joint units <-> counts, and the [bus] / [[drives]] sections read from a machine file.
#include <gtest/gtest.h>

#include <cmath>

#include "hal/BusConfig.hpp"

namespace nurbsd::hal {
namespace {

TEST(DriveMapping, ScaleSignOffset) {
  const DriveMapping m{2, "X", 0, 1000.0, -1, 500};
  EXPECT_EQ(m.to_counts(12.345), -11845);  // -12345 + 500
  EXPECT_DOUBLE_EQ(m.to_joint(-11845), 12.345);
  EXPECT_EQ(m.to_counts(0.0), 500);
}

TEST(DriveMapping, RoundTrips) {
  const DriveMapping rotary{4, "A1", 0, 10000.0 / 3.0, 1, -77};  // counts per degree, not a whole number
  for (std::int32_t c = -2'000'000; c <= 2'000'000; c += 12345) EXPECT_EQ(rotary.to_counts(rotary.to_joint(c)), c);
  for (double v = -180; v <= 180; v += 0.37) {
    const double back = rotary.to_joint(*rotary.to_counts(v));
    EXPECT_LE(std::abs(back - v), 0.5 / rotary.counts_per_unit + 1e-12);  // half a count
  }
}

TEST(DriveMapping, BeyondInteger32IsReportedNotClamped) {
  const DriveMapping m{1, "X", 0, 1000.0, 1, 0};
  EXPECT_FALSE(m.to_counts(3e6));
  EXPECT_FALSE(m.to_counts(-3e6));
  EXPECT_FALSE(m.to_counts(std::nan("")));
  EXPECT_EQ(m.to_counts(2147483.647), 2147483647);
}

constexpr const char* gantry = R"(
name = "gantry"
kind = "gantry_xyz"
[cycle]
hz = 1000
[bus]
bitrate = 1000000
heartbeat_ms = 100
following_error_window = 1000
[[joints]]
name = "X"
[[joints]]
name = "Y"
[[drives]]
node = 1
joint = "X"
counts_per_unit = 1000
sign = 1
offset_counts = 0
[[drives]]
node = 2
joint = "X"
counts_per_unit = 1000
sign = -1
offset_counts = 250
[[drives]]
node = 3
joint = "Y"
counts_per_unit = 2000.5
)";

BusConfig read(const std::string& text) { return read_bus_config(toml::parse(std::string_view(text), std::string_view("machines/test.toml")), "machines/test.toml"); }

std::string error_of(const std::string& text) {
  try {
    read(text);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  text.replace(text.find(from), from.size(), to);
  return text;
}

TEST(BusConfig, ReadsDualMotorGantry) {
  const auto c = read(gantry);
  EXPECT_EQ(c.cycle_hz, 1000);
  EXPECT_EQ(c.bitrate, 1'000'000u);
  EXPECT_EQ(c.heartbeat_ms, 100);
  EXPECT_EQ(c.following_error_window, 1000u);
  ASSERT_EQ(c.drives.size(), 3u);
  EXPECT_EQ(c.drives[1].joint_index, 0u);
  EXPECT_EQ(c.drives[1].sign, -1);
  EXPECT_EQ(c.drives[1].offset_counts, 250);
  EXPECT_EQ(c.drives[2].joint_index, 1u);
  EXPECT_EQ(c.drives[2].sign, 1);  // default
  EXPECT_DOUBLE_EQ(c.drives[2].counts_per_unit, 2000.5);
  EXPECT_EQ(c.nodes(), (std::vector<std::uint8_t>{1, 2, 3}));
  EXPECT_EQ(c.cycle_ns(), 1'000'000);
  EXPECT_EQ(c.heartbeat_timeout_ns(), 150'000'000);
}

TEST(BusConfig, ErrorsNameFileLineKeyAndExpectation) {
  auto e = error_of(replaced(gantry, "bitrate = 1000000", "bitrate = 2000000"));
  EXPECT_NE(e.find("machines/test.toml:7:11: [bus].bitrate: expected an integer in [10000, 1000000]"),
            std::string::npos)
      << e;
  e = error_of(replaced(gantry, "joint = \"Y\"", "joint = \"Q\""));
  EXPECT_NE(e.find("[[drives]][2].joint: expected the name of one of the [[joints]], not 'Q'"), std::string::npos) << e;
  e = error_of(replaced(gantry, "node = 3", "node = 2"));
  EXPECT_NE(e.find("[[drives]][2].node: expected a node id not used by another drive"), std::string::npos) << e;
  e = error_of(replaced(gantry, "node = 3", "node = 128"));
  EXPECT_NE(e.find("[[drives]][2].node: expected an integer in [1, 127]"), std::string::npos) << e;
  e = error_of(replaced(gantry, "counts_per_unit = 2000.5", "counts_per_unit = 0"));
  EXPECT_NE(e.find("counts_per_unit: expected a number in (0, "), std::string::npos) << e;
  e = error_of(replaced(gantry, "sign = -1", "sign = 0"));
  EXPECT_NE(e.find("[[drives]][1].sign: expected 1 or -1"), std::string::npos) << e;
  e = error_of(replaced(gantry, "heartbeat_ms = 100\n", ""));
  EXPECT_NE(e.find("[bus].heartbeat_ms: expected an integer in [1, 65535] (missing)"), std::string::npos) << e;
  e = error_of(replaced(gantry, "joint = \"Y\"", "joint = \"X\""));
  EXPECT_NE(e.find("[[drives]]: expected a drive for joint 'Y'"), std::string::npos) << e;
}

TEST(BusConfig, FailSafeDefaultsAndTheMachineFilesChoices) {
  const auto d = read(gantry);
  EXPECT_EQ(d.master_node, 127);
  EXPECT_EQ(d.master_heartbeat_ms, 50);
  EXPECT_EQ(d.master_heartbeat_timeout_ms, 150) << "three producer periods";
  EXPECT_EQ(d.abort_connection, AbortConnection::quick_stop);
  EXPECT_EQ(d.quick_stop_option, 2);
  EXPECT_EQ(d.fault_reaction, 2);
  EXPECT_EQ(d.tpdo_timeout_cycles, 20) << "20 ms at 1 kHz";
  EXPECT_FALSE(d.enable_at_start);
  EXPECT_EQ(d.master_consumer_entry(), 0x007F'0096u);

  const auto c = read(replaced(gantry, "following_error_window = 1000\n",
                               "following_error_window = 1000\nmaster_node = 100\nmaster_heartbeat_ms = 20\n"
                               "master_heartbeat_timeout_ms = 70\nabort_connection = \"disable_voltage\"\n"
                               "quick_stop_option = 6\nfault_reaction = 1\ntpdo_timeout_ms = 5\nenable_at_start = true\n"));
  EXPECT_EQ(c.master_node, 100);
  EXPECT_EQ(c.master_heartbeat_timeout_ms, 70);
  EXPECT_EQ(c.abort_connection, AbortConnection::disable_voltage);
  EXPECT_EQ(c.quick_stop_option, 6);
  EXPECT_EQ(c.fault_reaction, 1);
  EXPECT_EQ(c.tpdo_timeout_cycles, 5);
  EXPECT_TRUE(c.enable_at_start);
  EXPECT_EQ(c.master_consumer_entry(), 0x0064'0046u);
}

TEST(BusConfig, FailSafeMistakesAreNamed) {
  const auto with = [](const std::string& lines) {
    return error_of(replaced(gantry, "following_error_window = 1000\n", "following_error_window = 1000\n" + lines));
  };
  auto e = with("master_node = 2\n");
  EXPECT_NE(e.find("[[drives]][1].node: expected a node id other than [bus].master_node (2)"), std::string::npos) << e;
  e = with("master_heartbeat_ms = 100\nmaster_heartbeat_timeout_ms = 100\n");
  EXPECT_NE(e.find("[bus].master_heartbeat_timeout_ms: expected an integer in [101, 65535]"), std::string::npos) << e;
  e = with("abort_connection = \"coast\"\n");
  EXPECT_NE(e.find("[bus].abort_connection: expected \"quick_stop\""), std::string::npos) << e;
  e = with("enable_at_start = 1\n");
  EXPECT_NE(e.find("[bus].enable_at_start: expected true or false"), std::string::npos) << e;
}

}  // namespace
}  // namespace nurbsd::hal
