#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/tools/DriveOnBus.hpp"

namespace nurbsd::drive_sim::test {
namespace {

std::vector<std::string> lines_of(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(DriveRecorder, RecordsEveryRpdoTargetWithNodeSyncCountAndTime) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("drive_recorder_" + std::to_string(::getpid()) + ".csv")).string();
  {
    DriveRecorder recorder(path);
    DriveSettings two;
    two.node_id = 2;
    DriveOnBus bus({DriveSettings{}, two}, &recorder);
    bus.nmt(0x01);
    bus.rpdo1(0x06, 100, 1);
    bus.rpdo1(0x06, -200, 2);
    bus.sync();
    bus.rpdo1(0x06, 300, 1);
    bus.sync();
    bus.must_write(0x607A, 0, 400, 4);  // a target over SDO counts as received too
    recorder.flush();
  }
  const auto lines = lines_of(path);
  std::filesystem::remove(path);
  EXPECT_EQ(lines[0], "node,sync_count,time_ns,target_position,statusword,position_actual,event,detail");
  auto fields = [](const std::string& line) {
    std::vector<std::string> out;
    std::stringstream ss(line + ",");
    for (std::string f; std::getline(ss, f, ',');) out.push_back(f);
    return out;
  };
  std::vector<std::string> targets;
  for (std::size_t i = 1; i < lines.size(); ++i)
    if (fields(lines[i]).at(6) == "target") targets.push_back(lines[i]);
  ASSERT_EQ(targets.size(), 4u);
  const std::vector<std::array<std::string, 3>> want = {{"1", "0", "100"}, {"2", "0", "-200"}, {"1", "1", "300"},
                                                        {"1", "2", "400"}};
  for (std::size_t i = 0; i < want.size(); ++i) {
    const auto f = fields(targets[i]);
    ASSERT_EQ(f.size(), 8u) << targets[i];
    EXPECT_EQ(f[0], want[i][0]);
    EXPECT_EQ(f[1], want[i][1]);
    EXPECT_GT(std::stoll(f[2]), 0) << "a time stamp";
    EXPECT_EQ(f[3], want[i][2]);
  }
}

TEST(DriveRecorder, RecordsTheDrivesOwnEventsWithStatuswordAndPosition) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("drive_events_" + std::to_string(::getpid()) + ".csv")).string();
  {
    DriveRecorder recorder(path);
    DriveOnBus bus({DriveSettings{}}, &recorder);
    bus.must_write(0x1016, 1, 0x007F'0064, 4);
    bus.must_write(0x6007, 0, 3, 2);
    bus.enable_in_csp(0);
    bus.send(0x77F, {0x05});
    for (int i = 0; i < 150; ++i) bus.advance(1'000'000);
  }
  const auto lines = lines_of(path);
  std::filesystem::remove(path);
  auto has = [&lines](const std::string& part) {
    for (const auto& l : lines)
      if (l.find(part) != std::string::npos) return true;
    return false;
  };
  EXPECT_TRUE(has(",state,Operation enabled"));
  EXPECT_TRUE(has(",heartbeat,"));
  EXPECT_TRUE(has(",heartbeat_lost,node 127"));
  EXPECT_TRUE(has(",state,Switch on disabled")) << "quick stop at standstill ends at once";
}

TEST(DriveRecorder, UnwritablePathIsAClearError) {
  EXPECT_THROW(DriveRecorder("/nonexistent-dir/x.csv"), std::runtime_error);
}

}  // namespace
}  // namespace nurbsd::drive_sim::test
