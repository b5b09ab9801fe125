// Each injectable fault, from the manufacturer objects 0x2000..0x2003 over SDO and from the
// command line's schedule (after N SYNC frames).
#include <algorithm>

#include <gtest/gtest.h>

#include "tests/tools/DriveOnBus.hpp"

namespace nurbsd::drive_sim::test {
namespace {

TEST(FaultInjection, StopHeartbeatOverSdo) {
  DriveOnBus bus;
  bus.must_write(0x1017, 0, 10, 2);
  bus.received();  // the boot-up message
  bus.advance(10'000'000);
  EXPECT_EQ(bus.received(0x701).size(), 1u);
  bus.must_write(0x2000, 0, 1, 1);
  for (int i = 0; i < 10; ++i) bus.advance(10'000'000);
  EXPECT_TRUE(bus.received(0x701).empty());
  EXPECT_EQ(bus.read(0x1017, 0), 10u) << "the producer time itself is unchanged";
}

TEST(FaultInjection, StopSdoAnswersTheWriteThenGoesSilent) {
  DriveOnBus bus;
  bus.must_write(0x2001, 0, 1, 1);
  bus.received();
  bus.send(0x601, {0x40, 0x00, 0x10, 0x00, 0, 0, 0, 0});
  EXPECT_TRUE(bus.received(0x581).empty());
  bus.nmt(0x81);  // a node reset brings the server back
  EXPECT_EQ(bus.read(0x1000, 0), 0x00020192u);
}

TEST(FaultInjection, EmcyCodeOverSdoFaultsTheDrive) {
  DriveOnBus bus;
  bus.enable_in_csp(0);
  bus.must_write(0x2002, 0, 0x4310, 2);  // excess temperature, drive
  const auto emcy = bus.received(0x81);
  ASSERT_EQ(emcy.size(), 1u);
  // Error register: generic + temperature.
  EXPECT_TRUE(same_frame(emcy[0], make_frame(0x81, {0x10, 0x43, 0x09, 0, 0, 0, 0, 0})));
  EXPECT_EQ(bus.drive().state(), Cia402State::fault) << "at standstill the fault reaction ends at once";
  EXPECT_EQ(bus.read(0x603F, 0), 0x4310u);
}

TEST(FaultInjection, AddedFollowingErrorOverSdoTripsTheWindow) {
  DriveOnBus bus;
  bus.must_write(0x6065, 0, 1000, 4);
  bus.enable_in_csp(0);
  bus.rpdo1(0x0F, 0);
  bus.sync();
  ASSERT_EQ(bus.drive().state(), Cia402State::operation_enabled);
  bus.must_write(0x2003, 0, 999, 4);
  bus.sync();
  EXPECT_EQ(bus.drive().state(), Cia402State::operation_enabled) << "999 counts are inside the window";
  EXPECT_EQ(std::int32_t(bus.read(0x60F4, 0)), 999);
  EXPECT_EQ(std::int32_t(bus.read(0x6064, 0)), -999) << "the encoder shows the lag";
  bus.must_write(0x2003, 0, 1001, 4);
  bus.sync();
  EXPECT_NE(bus.drive().state(), Cia402State::operation_enabled);
  EXPECT_EQ(bus.read(0x603F, 0), 0x8611u);
}

TEST(FaultInjection, ScheduledFaultsStartAtTheirSyncCount) {
  DriveSettings settings;
  settings.faults = {
      {FaultKind::stop_heartbeat, 1, 1, 3},
      {FaultKind::emcy_fault, 1, 0x5530, 5},
  };
  DriveOnBus bus({settings});
  bus.must_write(0x1017, 0, 1, 2);
  bus.nmt(0x01);
  bus.received();
  for (int sync = 1; sync <= 6; ++sync) {
    bus.advance(1'000'000);
    const bool beat = !bus.received(0x701).empty();
    bus.sync();
    EXPECT_EQ(beat, sync <= 3) << "heartbeat before SYNC " << sync;
    EXPECT_EQ(bus.drive().state() == Cia402State::fault, sync >= 5) << "after SYNC " << sync;
  }
}

TEST(FaultInjection, ScheduledAtZeroHoldsFromPowerOnAndAfterResetNode) {
  DriveSettings settings;
  settings.faults = {{FaultKind::stop_sdo, 1, 1, 0}};
  DriveOnBus bus({settings});
  bus.send(0x601, {0x40, 0x00, 0x10, 0x00, 0, 0, 0, 0});
  EXPECT_TRUE(bus.received(0x581).empty());
  bus.nmt(0x81);
  bus.send(0x601, {0x40, 0x00, 0x10, 0x00, 0, 0, 0, 0});
  EXPECT_TRUE(bus.received(0x581).empty());
}

TEST(FaultInjection, ScheduledFollowingErrorFaultsAMovingDrive) {
  DriveSettings settings;
  settings.faults = {{FaultKind::following_error, 1, 20'000, 10}};
  DriveOnBus bus({settings});
  bus.enable_in_csp(0);  // 3 SYNCs
  std::int32_t target = 0;
  EXPECT_EQ(3 + bus.ramp_while_enabled(target, 10, 100), 10);
  EXPECT_EQ(bus.read(0x603F, 0), 0x8611u);
}

}  // namespace
}  // namespace nurbsd::drive_sim::test

namespace nurbsd::drive_sim::test {
namespace {

TEST(FaultInjection, QuickStopByItselfLeavesOperationEnabledWithoutAFault) {
  DriveOnBus bus;
  bus.enable_in_csp(0);
  bus.must_write(0x2004, 0, 1, 1);
  EXPECT_EQ(bus.drive().state(), Cia402State::switch_on_disabled) << "at standstill option 2 ends at once";
  EXPECT_EQ(bus.read(0x6041, 0) & 0x0008, 0u) << "no fault bit";
  EXPECT_TRUE(bus.received(0x81).empty()) << "no EMCY";
}

TEST(FaultInjection, StopTpdoKeepsTheHeartbeat) {
  DriveOnBus bus;
  bus.must_write(0x1017, 0, 10, 2);
  bus.enable_in_csp(0);
  bus.must_write(0x2005, 0, 1, 1);
  bus.received();
  for (int i = 0; i < 5; ++i) {
    bus.sync();
    bus.advance(10'000'000);
  }
  EXPECT_TRUE(bus.received(0x181).empty());
  bus.sync();
  bus.advance(10'000'000);
  EXPECT_FALSE(bus.received(0x701).empty());
}

TEST(FaultInjection, PositionJumpShowsInThePositionActual) {
  DriveOnBus bus;
  bus.enable_in_csp(0);
  bus.must_write(0x2006, 0, 50'000, 4);
  EXPECT_EQ(std::int32_t(bus.read(0x6064, 0)), 50'000);
  EXPECT_DOUBLE_EQ(bus.drive().motor_position(), 0.0) << "the motor did not move";
}

TEST(FaultInjection, PositionJumpIsNoFollowingErrorOfTheDrive) {
  DriveOnBus bus;
  bus.must_write(0x6065, 0, 1000, 4);  // following error window, counts; time out 0x6066 = 0
  bus.enable_in_csp(0);
  bus.must_write(0x2006, 0, 50'000, 4);
  for (int i = 0; i < 5; ++i) {
    bus.rpdo1(0x0F, 0);
    bus.sync();
  }
  const auto frames = bus.received();
  const auto tpdo = std::find_if(frames.rbegin(), frames.rend(), [](const hal::CanFrame& f) { return f.id == 0x181; });
  ASSERT_NE(tpdo, frames.rend());
  EXPECT_EQ(std::int32_t(tpdo->data[2] | tpdo->data[3] << 8 | tpdo->data[4] << 16 | std::uint32_t(tpdo->data[5]) << 24),
            50'000) << "the TPDO carries the jump";
  EXPECT_TRUE(std::none_of(frames.begin(), frames.end(), [](const hal::CanFrame& f) { return f.id == 0x81; }))
      << "no EMCY: the drive's own loop follows its target";
  EXPECT_EQ(bus.drive().state(), Cia402State::operation_enabled);
}

TEST(FaultInjection, IgnoredSyncMeansNoStepAndNoTpdo) {
  DriveOnBus bus;
  bus.enable_in_csp(0);
  const auto before = bus.drive().sync_count();
  bus.must_write(0x2007, 0, 1, 1);
  bus.received();
  bus.rpdo1(0x0F, 1000);
  bus.sync();
  EXPECT_EQ(bus.drive().sync_count(), before);
  EXPECT_TRUE(bus.received(0x181).empty());
  EXPECT_DOUBLE_EQ(bus.drive().motor_position(), 0.0);
}

TEST(FaultInjection, ScheduledQuickStopAfterSyncs) {
  DriveSettings settings;
  settings.faults.push_back(parse_scheduled_fault(FaultKind::quick_stop, "1@5"));
  DriveOnBus bus({settings});
  bus.enable_in_csp(0);  // three SYNCs
  bus.rpdo1(0x0F, 0);
  bus.sync();
  EXPECT_EQ(bus.drive().state(), Cia402State::operation_enabled);
  bus.sync();
  EXPECT_NE(bus.drive().state(), Cia402State::operation_enabled);
}

}  // namespace
}  // namespace nurbsd::drive_sim::test
