// The lock-free first-fault latch: first writer wins, readers never see a torn fault, clear re-arms.
#include "hal/FaultLatch.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

namespace nurbsd::hal {
namespace {

DriveFault fault(DriveFault::Kind kind, std::uint8_t node, std::int64_t value) {
  return {kind, node, std::uint16_t(0x1000 + node), std::uint8_t(node), value, value * 3, value * 7};
}

TEST(FaultLatch, FirstFaultWinsUntilCleared) {
  FaultLatch latch;
  EXPECT_FALSE(latch.latched());
  EXPECT_EQ(latch.get().kind, DriveFault::Kind::none);
  EXPECT_TRUE(latch.raise(fault(DriveFault::Kind::tpdo_missing, 4, 21)));
  EXPECT_FALSE(latch.raise(fault(DriveFault::Kind::bus_off, 0, 1)));
  const DriveFault f = latch.get();
  EXPECT_EQ(f.kind, DriveFault::Kind::tpdo_missing);
  EXPECT_EQ(f.node, 4);
  EXPECT_EQ(f.emcy_code, 0x1004);
  EXPECT_EQ(f.error_register, 4);
  EXPECT_EQ(f.value, 21);
  EXPECT_EQ(f.cycle, 63);
  EXPECT_EQ(f.limit, 147);
  latch.clear();
  EXPECT_FALSE(latch.latched());
  EXPECT_TRUE(latch.raise(fault(DriveFault::Kind::bus_off, 0, 1)));
  EXPECT_EQ(latch.get().kind, DriveFault::Kind::bus_off);
}

TEST(FaultLatch, RacingWritersLatchExactlyOneWholeFaultThatEveryReaderSees) {
  for (int round = 0; round < 200; ++round) {
    FaultLatch latch;
    std::atomic<int> winners{0};
    std::atomic<bool> go{false};
    std::vector<std::thread> writers;
    for (int w = 1; w <= 4; ++w) {
      writers.emplace_back([&, w] {
        while (!go.load()) {
        }
        if (latch.raise(fault(DriveFault::Kind::position_jump, std::uint8_t(w), 1000 * w))) ++winners;
      });
    }
    std::thread reader([&] {
      while (!go.load()) {
      }
      for (int i = 0; i < 2000; ++i) {
        const DriveFault f = latch.get();
        if (f.kind == DriveFault::Kind::none) continue;
        // Every field from one writer: never a mix of two.
        ASSERT_EQ(f.value, 1000 * f.node);
        ASSERT_EQ(f.cycle, 3000 * f.node);
        ASSERT_EQ(f.emcy_code, 0x1000 + f.node);
      }
    });
    go = true;
    for (auto& t : writers) t.join();
    reader.join();
    EXPECT_EQ(winners.load(), 1);
    EXPECT_TRUE(latch.latched());
  }
}

}  // namespace
}  // namespace nurbsd::hal
