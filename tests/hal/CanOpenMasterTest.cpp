// The cyclic master against scripted CiA 402 drives on a loopback segment, one cycle at a time on an
// explicit clock: enabling with target = actual, setpoints in counts, and each fault ending in a stop.
#include <gtest/gtest.h>

#include <thread>

#include "hal/CanOpenMaster.hpp"
#include "tests/hal/FakeCanopenSlave.hpp"

namespace nurbsd::hal {
namespace {

using test::FakeCanopenSlave;
constexpr std::int64_t ms = 1'000'000;

BusConfig gantry_config() {
  BusConfig c;
  c.cycle_hz = 1000;
  c.heartbeat_ms = 100;
  c.following_error_window = 1000;
  c.joints = {"X", "Y"};
  c.drives = {DriveMapping{1, "X", 0, 1000.0, 1, 0}, DriveMapping{2, "X", 0, 1000.0, -1, 250},
              DriveMapping{3, "Y", 1, 500.0, 1, 0}};
  // As bring-up reads 0x607F: 1000 counts per 1 ms cycle at most, so a TPDO may move 2001 counts.
  for (auto& d : c.drives) d.max_velocity_counts_s = 1'000'000;
  return c;
}

struct MasterFixture : ::testing::Test {
  std::shared_ptr<LoopbackSegment> segment = LoopbackSegment::create();
  std::shared_ptr<LoopbackCanBus> bus = segment->attach();
  BusConfig config = gantry_config();
  CanOpenMaster master{*bus, config};
  std::vector<std::unique_ptr<FakeCanopenSlave>> slaves;
  std::int64_t cycle = 0;
  std::vector<bool> heartbeating{true, true, true};

  void SetUp() override {
    for (std::uint8_t n = 1; n <= 3; ++n) {
      slaves.push_back(std::make_unique<FakeCanopenSlave>(segment, n));
      slaves.back()->drive = true;
    }
    slaves[0]->set_position(5000);    // X = 5 mm
    slaves[1]->set_position(-4750);   // X = 5 mm on the mirrored motor: -(5000) + 250
    slaves[2]->set_position(1000);    // Y = 2 mm
    for (auto& s : slaves) {
      s->send(0x000, {0x01, 0x00});  // as bring-up leaves them: Operational
      s->poll();
    }
  }

  // One cycle: master read, `move` as the controller, master write; then the drives react.
  template <class Move>
  void run_cycle(Move move) {
    const CycleContext ctx{cycle, cycle * ms, 0.001};
    if (cycle % 100 == 0)
      for (std::size_t i = 0; i < slaves.size(); ++i)
        if (heartbeating[i]) slaves[i]->send_heartbeat(0x05);
    master.read(ctx);
    move(master.joints());
    master.write(ctx);
    for (auto& s : slaves) s->poll();
    ++cycle;
  }
  void run_cycle() {
    run_cycle([](JointIo&) {});
  }
  void enable() {
    master.request_enable();
    for (int i = 0; i < 20 && !master.enabled(); ++i) run_cycle();
    ASSERT_TRUE(master.enabled());
  }
  // RPDO1 frames the drive `node` received, as (controlword, target).
  std::vector<std::pair<std::uint16_t, std::int32_t>> rpdos(std::uint8_t node) {
    std::vector<std::pair<std::uint16_t, std::int32_t>> out;
    for (const auto& f : slaves[node - 1]->received())
      if (f.id == 0x200u + node && f.dlc == 6)
        out.emplace_back(std::uint16_t(f.data[0] | f.data[1] << 8),
                         std::int32_t(f.data[2] | f.data[3] << 8 | f.data[4] << 16 | std::uint32_t(f.data[5]) << 24));
    return out;
  }
};

TEST_F(MasterFixture, EnablesEveryDriveHoldingTargetAtActual) {
  enable();
  EXPECT_FALSE(master.has_fault());
  for (std::uint8_t node = 1; node <= 3; ++node) {
    const auto r = rpdos(node);
    const std::int32_t start = slaves[node - 1]->position();
    bool shutdown = false, switch_on = false, enable_op = false;
    for (const auto& [cw, target] : r) {
      EXPECT_EQ(target, start) << "node " << int(node);  // never moved while enabling
      shutdown |= cw == 0x0006;
      switch_on |= shutdown && cw == 0x0007;
      enable_op |= switch_on && cw == 0x000F;
    }
    EXPECT_TRUE(enable_op) << "node " << int(node) << ": shutdown, switch on, enable operation in order";
    EXPECT_EQ(slaves[node - 1]->statusword(), 0x0237);
  }
  EXPECT_DOUBLE_EQ(master.joints().actual[0], 5.0);
  EXPECT_DOUBLE_EQ(master.joints().actual[1], 2.0);
}

TEST_F(MasterFixture, OneSyncAndOneRpdoPerDrivePerCycleInCounts) {
  enable();
  for (auto& s : slaves) s->clear_received();
  for (int k = 1; k <= 50; ++k) run_cycle([k](JointIo& io) { io.target[0] = 5.0 + 0.01 * k; io.target[1] = 2.0 - 0.002 * k; });
  EXPECT_FALSE(master.has_fault());
  int syncs = 0;
  for (const auto& f : slaves[0]->received()) syncs += f.id == 0x080;
  EXPECT_EQ(syncs, 50);
  const auto x1 = rpdos(1), x2 = rpdos(2), y = rpdos(3);
  ASSERT_EQ(x1.size(), 50u);
  ASSERT_EQ(x2.size(), 50u);
  ASSERT_EQ(y.size(), 50u);
  for (int k = 1; k <= 50; ++k) {
    EXPECT_EQ(x1[k - 1].second, 5000 + 10 * k);
    EXPECT_EQ(x2[k - 1].second, -(5000 + 10 * k) + 250);  // the mirrored gantry motor
    EXPECT_EQ(y[k - 1].second, 1000 - k);
    EXPECT_EQ(x1[k - 1].first, 0x000F);
  }
}

TEST_F(MasterFixture, EmergencyStopsEveryDriveWithTheCodeDecoded) {
  enable();
  slaves[2]->fault_code = 0x2310;
  const std::int64_t injected = cycle;
  for (int i = 0; i < 5 && !master.has_fault(); ++i) run_cycle();
  ASSERT_TRUE(master.has_fault());
  const auto f = master.fault();
  EXPECT_EQ(f.kind, DriveFault::Kind::emergency);
  EXPECT_EQ(f.node, 3);
  EXPECT_EQ(f.emcy_code, 0x2310);
  // Sent on the SYNC after injection, read in the next cycle.
  EXPECT_LE(f.cycle - injected, 1);
  EXPECT_NE(describe(f).find("EMCY 0x2310 Continuous over current"), std::string::npos) << describe(f);
  run_cycle();
  EXPECT_EQ(rpdos(1).back().first, 0x0002);  // quick stop on the healthy drives
  EXPECT_EQ(slaves[0]->statusword(), 0x0217);
  EXPECT_TRUE(master.joints().faulted);
  EXPECT_FALSE(master.joints().enabled);
}

TEST_F(MasterFixture, SilentDriveFaultsAfterItsHeartbeatConsumerTime) {
  enable();
  while (cycle < 300) run_cycle();
  heartbeating[1] = false;  // node 2's last heartbeat went out at cycle 200 (t = 200 ms)
  while (cycle < 600 && !master.has_fault()) run_cycle();
  ASSERT_TRUE(master.has_fault());
  const auto f = master.fault();
  EXPECT_EQ(f.kind, DriveFault::Kind::heartbeat_lost);
  EXPECT_EQ(f.node, 2);
  // Consumer time 150 ms: the first cycle after 350 ms.
  EXPECT_EQ(f.cycle, 351);
  run_cycle();
  EXPECT_EQ(rpdos(1).back().first, 0x0002);
}

TEST_F(MasterFixture, FollowingErrorOverTheWindowStops) {
  enable();
  for (int i = 0; i < 10; ++i) run_cycle();
  EXPECT_FALSE(master.has_fault());  // an ideal drive follows with zero error at the two-cycle lag
  slaves[0]->following_error = 999;
  for (int i = 0; i < 10; ++i) run_cycle();
  EXPECT_FALSE(master.has_fault());
  slaves[0]->following_error = 1001;
  const std::int64_t injected = cycle;
  for (int i = 0; i < 5 && !master.has_fault(); ++i) run_cycle();
  ASSERT_TRUE(master.has_fault());
  EXPECT_EQ(master.fault().kind, DriveFault::Kind::following_error);
  EXPECT_EQ(master.fault().node, 1);
  EXPECT_EQ(master.fault().value, 1001);
  EXPECT_LE(master.fault().cycle - injected, 1);
  run_cycle();
  EXPECT_EQ(rpdos(3).back().first, 0x0002);
}

TEST_F(MasterFixture, RackedGantryIsRefusedBeforeItMoves) {
  // The mirrored X motor stands 1500 counts further along X than the other at power-on.
  slaves[1]->set_position(-4750 - 1500);
  master.request_enable();
  for (int i = 0; i < 5 && !master.has_fault(); ++i) run_cycle();
  ASSERT_TRUE(master.has_fault());
  EXPECT_EQ(master.fault().kind, DriveFault::Kind::gantry_skew);
  EXPECT_EQ(master.fault().node, 2);
  EXPECT_EQ(master.fault().value, 1500);
  EXPECT_FALSE(master.enabled());
}

TEST_F(MasterFixture, GantryWithinTheWindowRuns) {
  slaves[1]->set_position(-4750 - 999);
  enable();
  for (int k = 1; k <= 20; ++k) run_cycle([](JointIo& io) { io.target[0] += 0.01; });
  EXPECT_FALSE(master.has_fault()) << describe(master.fault());
}

TEST_F(MasterFixture, TargetBeyondCountsRangeIsAFault) {
  enable();
  run_cycle([](JointIo& io) { io.target[1] = 1e7; });  // 5e9 counts
  ASSERT_TRUE(master.has_fault());
  EXPECT_EQ(master.fault().kind, DriveFault::Kind::target_out_of_range);
  EXPECT_EQ(master.fault().node, 3);
  EXPECT_EQ(rpdos(3).back().second, 1000);  // held, not clamped
}

TEST_F(MasterFixture, FaultResetAndReEnable) {
  enable();
  slaves[0]->fault_code = 0x7121;
  for (int i = 0; i < 5; ++i) run_cycle();
  ASSERT_TRUE(master.has_fault());
  master.request_fault_reset();
  for (int i = 0; i < 5; ++i) run_cycle();
  EXPECT_FALSE(master.has_fault());
  bool edge = false;
  for (const auto& [cw, target] : rpdos(1)) edge |= cw == 0x0080;
  EXPECT_TRUE(edge);
  enable();
  EXPECT_EQ(slaves[0]->statusword(), 0x0237);
}


// --- fail-safe: the master's heartbeat, and the faults a drive shows without a fault bit ---------

TEST_F(MasterFixture, SendsItsOwnHeartbeatEveryPeriodForTheDrivesToConsume) {
  for (int i = 0; i < 1000; ++i) run_cycle();
  std::vector<std::int64_t> at;
  for (const auto& f : slaves[0]->received())
    if (f.id == 0x700u + config.master_node) {
      ASSERT_EQ(f.dlc, 1);
      EXPECT_EQ(f.data[0], 0x05) << "Operational";
      at.push_back(0);
    }
  EXPECT_EQ(at.size(), 20u) << "every 50 ms over 1 s";
}

TEST_F(MasterFixture, ADriveLeavingOperationEnabledWithoutAFaultStopsEveryDrive) {
  enable();
  for (int i = 0; i < 5; ++i) run_cycle();
  slaves[2]->quick_stop_by_itself = true;  // its own quick-stop input, STO: no fault bit
  const std::int64_t injected = cycle;
  for (int i = 0; i < 5 && !master.has_fault(); ++i) run_cycle();
  ASSERT_TRUE(master.has_fault());
  const DriveFault f = master.fault();
  EXPECT_EQ(f.kind, DriveFault::Kind::left_operation_enabled);
  EXPECT_EQ(f.node, 3);
  EXPECT_EQ(std::uint16_t(f.value), 0x0217);
  EXPECT_LE(f.cycle - injected, 1) << "seen in the TPDO answering the next SYNC";
  EXPECT_NE(describe(f).find("Quick stop active"), std::string::npos) << describe(f);
  run_cycle();
  EXPECT_EQ(rpdos(1).back().first, 0x0002);
  EXPECT_EQ(rpdos(2).back().first, 0x0002);
  // Nothing walks it back: the goal is the stop, until a reset and a new enable.
  slaves[2]->quick_stop_by_itself = false;
  for (int i = 0; i < 20; ++i) run_cycle();
  EXPECT_NE(rpdos(3).back().first, 0x000F);
  EXPECT_FALSE(master.enabled());
}

TEST_F(MasterFixture, TpdosThatStopComingFaultAfterTheTimeoutWhileTheHeartbeatGoesOn) {
  enable();
  slaves[1]->mute_tpdo = true;
  const std::int64_t muted = cycle;
  for (int i = 0; i < 50 && !master.has_fault(); ++i) run_cycle();
  ASSERT_TRUE(master.has_fault());
  EXPECT_EQ(master.fault().kind, DriveFault::Kind::tpdo_missing);
  EXPECT_EQ(master.fault().node, 2);
  EXPECT_EQ(master.fault().cycle - muted, config.tpdo_timeout_cycles + 1)
      << "the first cycle past " << config.tpdo_timeout_cycles << " silent ones";
}

TEST_F(MasterFixture, APositionThatJumpsFurtherThanTheDrivesVelocityLimitIsAFault) {
  enable();
  for (int k = 1; k <= 5; ++k) run_cycle([](JointIo& io) { io.target[0] += 0.9; });  // 900 counts a cycle: fine
  EXPECT_FALSE(master.has_fault()) << describe(master.fault());
  slaves[1]->position_jump = 5000;  // a foreign frame, a garbage encoder value
  for (int i = 0; i < 3 && !master.has_fault(); ++i) run_cycle();
  ASSERT_TRUE(master.has_fault());
  EXPECT_EQ(master.fault().kind, DriveFault::Kind::position_jump);
  EXPECT_EQ(master.fault().node, 2);
  EXPECT_EQ(master.fault().limit, 2001);
  EXPECT_GT(master.fault().value, 2001);
}

TEST_F(MasterFixture, AfterAJumpTheDriveSilentWhileItsFaultIsResetComesBackWithoutAJump) {
  enable();
  slaves[2]->position_jump = 50'000;
  for (int i = 0; i < 3 && !master.has_fault(); ++i) run_cycle();
  ASSERT_EQ(master.fault().kind, DriveFault::Kind::position_jump);
  // Silent for 100 cycles (pre-operational) while the jump goes away; its first TPDO after the reset moves
  // the position back by 50000 counts, within what 100 cycles allow (100 x 2001): no new fault.
  slaves[2]->mute_tpdo = true;
  for (int i = 0; i < 100; ++i) run_cycle();
  slaves[2]->position_jump = 0;
  slaves[2]->mute_tpdo = false;
  master.request_fault_reset();
  for (int i = 0; i < 10; ++i) run_cycle();
  EXPECT_FALSE(master.has_fault()) << describe(master.fault());
  // A jump in one cycle is still one.
  slaves[2]->position_jump = 50'000;
  for (int i = 0; i < 3 && !master.has_fault(); ++i) run_cycle();
  EXPECT_EQ(master.fault().kind, DriveFault::Kind::position_jump);
}

TEST_F(MasterFixture, AFaultRaisedFromAnotherThreadStopsEveryDriveInTheNextCycle) {
  enable();
  std::thread([this] { master.raise({DriveFault::Kind::planner_deadline, 0, 0, 0, 45'000'000, 0, 40'000'000}); }).join();
  run_cycle();
  ASSERT_TRUE(master.has_fault());
  EXPECT_EQ(master.fault().kind, DriveFault::Kind::planner_deadline);
  for (std::uint8_t node = 1; node <= 3; ++node) EXPECT_EQ(rpdos(node).back().first, 0x0002) << int(node);
  EXPECT_NE(describe(master.fault()).find("no progress for 45.0 ms"), std::string::npos) << describe(master.fault());
}

TEST_F(MasterFixture, ADriveFaultThePlannerSurvivesStopsTheOthersAlongThePath) {
  enable();
  bool rest = false;
  auto path = [&rest](JointIo& io) {
    io.path_stop_possible = !io.faulted;
    io.target[0] += 0.01;
    io.path_stopped = rest;
  };
  for (int i = 0; i < 5; ++i) run_cycle(path);
  slaves[2]->quick_stop_by_itself = true;  // the Y drive, alone on its joint
  for (int i = 0; i < 5 && !master.has_fault(); ++i) run_cycle(path);
  ASSERT_TRUE(master.has_fault());
  EXPECT_TRUE(master.stopping_on_path());
  const std::int32_t x_then = rpdos(1).back().second;
  for (int i = 0; i < 10; ++i) run_cycle(path);
  EXPECT_EQ(rpdos(1).back().first, 0x000F) << "X stays enabled on the path";
  EXPECT_EQ(rpdos(1).back().second, x_then + 100) << "and follows it";
  EXPECT_EQ(rpdos(3).back().first, 0x0002) << "the failed drive is quick-stopped";
  rest = true;  // the planner's abort came to rest
  run_cycle(path);
  run_cycle(path);
  EXPECT_FALSE(master.stopping_on_path());
  EXPECT_EQ(rpdos(1).back().first, 0x0002);
  EXPECT_EQ(rpdos(2).back().first, 0x0002);
}

TEST_F(MasterFixture, ADriveOnCoupledJointsStopsEveryDriveAtOnceEvenWhenThePathCouldStop) {
  master.set_joint_groups({0, 0});  // X and Y move together (as a gantry's Y1 and Y2 do)
  enable();
  auto path = [](JointIo& io) { io.path_stop_possible = !io.faulted; };
  for (int i = 0; i < 5; ++i) run_cycle(path);
  slaves[2]->quick_stop_by_itself = true;
  for (int i = 0; i < 5 && !master.has_fault(); ++i) run_cycle(path);
  ASSERT_TRUE(master.has_fault());
  EXPECT_FALSE(master.stopping_on_path());
  run_cycle(path);
  EXPECT_EQ(rpdos(1).back().first, 0x0002);
}

TEST_F(MasterFixture, ResetClearsTheFaultButEnablesNothing) {
  enable();
  slaves[0]->fault_code = 0x5530;
  for (int i = 0; i < 5 && !master.has_fault(); ++i) run_cycle();
  ASSERT_TRUE(master.has_fault());
  master.request_fault_reset();
  for (int i = 0; i < 20; ++i) run_cycle();
  EXPECT_FALSE(master.has_fault()) << describe(master.fault());
  EXPECT_FALSE(master.enabled());
  for (std::uint8_t node = 1; node <= 3; ++node) {
    EXPECT_EQ(rpdos(node).back().first, 0x0000) << "node " << int(node) << " left disabled";
    EXPECT_EQ(slaves[node - 1]->statusword(), 0x0250) << "switch on disabled";
  }
}

}  // namespace
}  // namespace nurbsd::hal
