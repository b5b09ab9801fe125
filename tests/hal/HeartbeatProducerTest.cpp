// The master's heartbeat producer: its frame (CiA 301 0x700 + node-ID, one byte, Operational) and its
// schedule on its own grid.
#include "hal/HeartbeatProducer.hpp"

#include <gtest/gtest.h>

namespace nurbsd::hal {
namespace {

constexpr std::int64_t ms = 1'000'000;

TEST(HeartbeatProducer, FrameIsNodeGuardIdWithTheOperationalState) {
  const CanFrame f = HeartbeatProducer(100, 50 * ms).frame();
  EXPECT_EQ(f.id, 0x764u);
  EXPECT_EQ(f.dlc, 1);
  EXPECT_EQ(f.data[0], 0x05);
}

TEST(HeartbeatProducer, DueAtOnceThenEveryPeriodOnItsGridAndAfterAStallNoBurst) {
  HeartbeatProducer p(127, 50 * ms);
  EXPECT_TRUE(p.due(1000 * ms));
  EXPECT_FALSE(p.due(1049 * ms));
  EXPECT_TRUE(p.due(1051 * ms));  // late by 1 ms: the next stays on the grid
  EXPECT_FALSE(p.due(1099 * ms));
  EXPECT_TRUE(p.due(1100 * ms));
  EXPECT_TRUE(p.due(1400 * ms));  // a stall: one heartbeat, not six
  EXPECT_FALSE(p.due(1449 * ms));
  EXPECT_TRUE(p.due(1450 * ms));
  EXPECT_EQ(p.sent(), 5u);
}

}  // namespace
}  // namespace nurbsd::hal
