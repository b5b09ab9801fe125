// The simulated drive losing its master, against CiA 301 (0x1016 heartbeat consumer, 0x1029 error
// behaviour, SYNC monitoring) and CiA 402 (0x6007 abort connection option code, 0x605A quick stop):
// when and how it leaves Operation enabled, and that it brakes on its own clock with no SYNC coming.
#include <gtest/gtest.h>

#include "tests/tools/DriveOnBus.hpp"

namespace nurbsd::drive_sim::test {
namespace {

constexpr std::int64_t ms = 1'000'000;
constexpr std::uint8_t master_node = 0x7F;
constexpr std::uint32_t consume_master_100ms = std::uint32_t(master_node) << 16 | 100;

void master_heartbeat(DriveOnBus& bus) { bus.send(0x700 + master_node, {0x05}); }

// Enabled in CSP, moving at `step` counts per 1 ms SYNC for `cycles`, heartbeat every 50 ms.
std::int32_t run_at_speed(DriveOnBus& bus, std::int32_t step, int cycles) {
  std::int32_t target = 0;
  for (int i = 0; i < cycles; ++i) {
    if (i % 50 == 0) master_heartbeat(bus);
    target += step;
    bus.rpdo1(0x0F, target);
    bus.sync();
    bus.advance(ms);
  }
  return target;
}

TEST(ConnectionLoss, ConsumerEntriesFollowCia301AndTwoForOneProducerAreRefused) {
  DriveOnBus bus;
  EXPECT_EQ(bus.read(0x1016, 0), 4u) << "four producers can be watched";
  bus.must_write(0x1016, 1, consume_master_100ms, 4);
  const hal::CanFrame refused = bus.write(0x1016, 2, std::uint32_t(master_node) << 16 | 250, 4);
  EXPECT_TRUE(same_frame(refused, make_frame(0x581, {0x80, 0x16, 0x10, 0x02, 0x43, 0x00, 0x04, 0x06})));
  bus.must_write(0x1016, 2, 0x0005'0064, 4);  // another producer is fine
  bus.must_write(0x1016, 2, 0, 4);            // and so is an unused entry
  EXPECT_EQ(bus.read(0x6007, 0), 1u) << "CiA 402 default: fault signal";
}

TEST(ConnectionLoss, MonitoringStartsWithTheFirstHeartbeat) {
  DriveOnBus bus;
  bus.must_write(0x1016, 1, consume_master_100ms, 4);
  bus.enable_in_csp(0);
  for (int i = 0; i < 500; ++i) bus.advance(ms);  // no heartbeat yet: not watched
  EXPECT_EQ(bus.drive().state(), Cia402State::operation_enabled);
  EXPECT_TRUE(bus.received(0x81).empty());
}

TEST(ConnectionLoss, LostHeartbeatQuickStopsOnTheRampAndBrakesWithoutSync) {
  DriveOnBus bus;
  bus.must_write(0x1016, 1, consume_master_100ms, 4);
  bus.must_write(0x6007, 0, 3, 2);  // quick stop
  bus.must_write(0x605A, 0, 2, 2);  // on the quick-stop ramp, then switch on disabled
  bus.must_write(0x6085, 0, 2'000'000, 4);
  bus.enable_in_csp(0);
  run_at_speed(bus, 100, 300);  // 100'000 counts/s
  master_heartbeat(bus);
  const std::int64_t last_heartbeat = bus.now_ns();
  bus.received();
  // The master dies: no SYNC, no RPDO, no heartbeat. Time alone passes.
  std::int64_t left_at = 0;
  double position_then = 0;
  while (bus.now_ns() - last_heartbeat < 300 * ms) {
    bus.advance(ms);
    if (!left_at && bus.drive().state() != Cia402State::operation_enabled) {
      left_at = bus.now_ns();
      position_then = bus.drive().motor_position();
    }
  }
  ASSERT_NE(left_at, 0);
  EXPECT_GT(left_at - last_heartbeat, 100 * ms);
  EXPECT_LE(left_at - last_heartbeat, 101 * ms) << "within the consumer time plus the timer's 1 ms";
  const auto emcy = bus.received(0x81);
  ASSERT_FALSE(emcy.empty());
  EXPECT_EQ(emcy.front().data[0] | emcy.front().data[1] << 8, 0x8130);
  EXPECT_EQ(emcy.front().data[2] & 0x11, 0x11) << "generic + communication error";
  // It braked on its ramp by its own clock: 100'000 counts/s at 2e6 counts/s^2 take 50 ms and 2500 counts.
  EXPECT_NEAR(bus.drive().motor_position() - position_then, 2500.0, 150.0);
  EXPECT_EQ(bus.drive().state(), Cia402State::switch_on_disabled);
  EXPECT_EQ(bus.drive().nmt_state(), NmtState::pre_operational) << "0x1029 default: to Pre-operational";
}

TEST(ConnectionLoss, AbortConnectionOptionsFaultDisableOrNothing) {
  for (const std::uint32_t option : {0u, 1u, 2u}) {
    DriveOnBus bus;
    bus.must_write(0x1016, 1, consume_master_100ms, 4);
    bus.must_write(0x6007, 0, option, 2);
    bus.enable_in_csp(0);
    master_heartbeat(bus);
    for (int i = 0; i < 150; ++i) bus.advance(ms);
    const Cia402State want[] = {Cia402State::operation_enabled, Cia402State::fault, Cia402State::switch_on_disabled};
    EXPECT_EQ(bus.drive().state(), want[option]) << "0x6007 = " << option;
    if (option == 1) {
      EXPECT_EQ(bus.read(0x603F, 0), 0x8130u);
    }
  }
}

TEST(ConnectionLoss, ErrorBehaviourStoppedOrNoChange) {
  for (const std::uint32_t behaviour : {1u, 2u}) {
    DriveOnBus bus;
    bus.must_write(0x1016, 1, consume_master_100ms, 4);
    bus.must_write(0x1029, 1, behaviour, 1);
    bus.must_write(0x6007, 0, 3, 2);
    bus.enable_in_csp(0);
    master_heartbeat(bus);
    for (int i = 0; i < 150; ++i) bus.advance(ms);
    EXPECT_EQ(bus.drive().nmt_state(), behaviour == 1 ? NmtState::operational : NmtState::stopped);
    EXPECT_NE(bus.drive().state(), Cia402State::operation_enabled);
  }
}

TEST(ConnectionLoss, NmtStopOrResetCommunicationWhileRunningIsAConnectionAbort) {
  for (const std::uint8_t command : {std::uint8_t(0x02), std::uint8_t(0x82)}) {
    DriveOnBus bus;
    bus.must_write(0x6007, 0, 3, 2);
    bus.enable_in_csp(0);
    bus.nmt(command);
    EXPECT_NE(bus.drive().state(), Cia402State::operation_enabled) << "NMT 0x" << std::hex << int(command);
  }
}

TEST(ConnectionLoss, SyncLossWhenMonitored) {
  DriveSettings monitored;
  monitored.sync_loss_cycles = 3;
  DriveOnBus bus({monitored});
  bus.must_write(0x1006, 0, 1000, 4);
  bus.must_write(0x6007, 0, 3, 2);
  bus.enable_in_csp(0);
  for (int i = 0; i < 10; ++i) {
    bus.sync();
    bus.advance(ms);
  }
  bus.received();
  EXPECT_EQ(bus.drive().state(), Cia402State::operation_enabled);
  bus.advance(2 * ms);  // 3 ms since the last SYNC: still in time
  EXPECT_EQ(bus.drive().state(), Cia402State::operation_enabled);
  bus.advance(ms);
  EXPECT_NE(bus.drive().state(), Cia402State::operation_enabled);
  const auto emcy = bus.received(0x81);
  ASSERT_EQ(emcy.size(), 1u);
  EXPECT_EQ(emcy[0].data[0] | emcy[0].data[1] << 8, 0x8100);
}

TEST(ConnectionLoss, SyncIsNotMonitoredUnlessAsked) {
  DriveOnBus bus;
  bus.must_write(0x1006, 0, 1000, 4);
  bus.must_write(0x6007, 0, 3, 2);
  bus.enable_in_csp(0);
  bus.sync();
  for (int i = 0; i < 100; ++i) bus.advance(ms);
  EXPECT_EQ(bus.drive().state(), Cia402State::operation_enabled);
}

}  // namespace
}  // namespace nurbsd::drive_sim::test
