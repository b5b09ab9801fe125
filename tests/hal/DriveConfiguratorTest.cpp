// The start-up SDO sequence, frame by frame, against CiA 301 / CiA 402 layouts written out by hand.
#include <gtest/gtest.h>

#include "hal/DriveConfigurator.hpp"
#include "tests/hal/FakeCanopenSlave.hpp"

namespace nurbsd::hal {
namespace {

using test::FakeCanopenSlave;
using Bytes = std::vector<std::uint8_t>;

BusConfig one_drive(double hz) {
  BusConfig c;
  c.cycle_hz = hz;
  c.heartbeat_ms = 100;
  c.following_error_window = 1000;
  c.joints = {"X"};
  c.drives = {DriveMapping{1, "X", 0, 1000.0, 1, 0}};
  return c;
}

struct ConfiguratorFixture : ::testing::Test {
  std::shared_ptr<LoopbackSegment> segment = LoopbackSegment::create();
  std::shared_ptr<LoopbackCanBus> master = segment->attach();
  FakeCanopenSlave slave{segment, 1};
  SdoClient sdo{*master, std::chrono::milliseconds(500)};

  void SetUp() override {
    slave.od[{0x1000, 0}] = {0x92, 0x01, 0x02, 0x00};  // CiA 402, servo drive
    slave.od[{0x6502, 0}] = {0xA1, 0x00, 0x00, 0x00};  // pp, homing, csp
    slave.od[{0x1008, 0}] = {'X', '1'};
  }
  std::vector<Bytes> requests() const { return slave.sdo_requests(); }
};

TEST_F(ConfiguratorFixture, SequenceFrameByFrame) {
  // A drive with only PDOs 1-3: the master must carry on past "object does not exist" for PDO 4.
  slave.abort_on[{0x1403, 1}] = 0x06020000;
  slave.abort_on[{0x1803, 1}] = 0x06020000;
  {
    FakeCanopenSlave::Serving serving(slave);
    DriveConfigurator(sdo, one_drive(1000)).configure(1);
  }
  const std::vector<Bytes> expected{
      {0x40, 0x00, 0x10, 0x00, 0, 0, 0, 0},  // read device type 0x1000
      {0x40, 0x02, 0x65, 0x00, 0, 0, 0, 0},  // read supported drive modes 0x6502
      {0x40, 0x08, 0x10, 0x00, 0, 0, 0, 0},  // read device name 0x1008
      {0x40, 0x7F, 0x60, 0x00, 0, 0, 0, 0},  // read max profile velocity 0x607F (absent here)
      {0x23, 0x01, 0x14, 0x01, 0x01, 0x03, 0x00, 0x80},  // RPDO2 COB-ID 0x301, invalid
      {0x23, 0x01, 0x18, 0x01, 0x81, 0x02, 0x00, 0x80},  // TPDO2 COB-ID 0x281, invalid
      {0x23, 0x02, 0x14, 0x01, 0x01, 0x04, 0x00, 0x80},  // RPDO3 0x401
      {0x23, 0x02, 0x18, 0x01, 0x81, 0x03, 0x00, 0x80},  // TPDO3 0x381
      {0x23, 0x03, 0x14, 0x01, 0x01, 0x05, 0x00, 0x80},  // RPDO4 0x501 (aborted: absent)
      {0x23, 0x03, 0x18, 0x01, 0x81, 0x04, 0x00, 0x80},  // TPDO4 0x481 (aborted: absent)
      {0x23, 0x00, 0x14, 0x01, 0x01, 0x02, 0x00, 0x80},  // RPDO1 0x201 invalid while mapping
      {0x2F, 0x00, 0x16, 0x00, 0x00, 0, 0, 0},           // RPDO1 map: 0 entries
      {0x23, 0x00, 0x16, 0x01, 0x10, 0x00, 0x40, 0x60},  // 0x6040:00, 16 bit (controlword)
      {0x23, 0x00, 0x16, 0x02, 0x20, 0x00, 0x7A, 0x60},  // 0x607A:00, 32 bit (target position)
      {0x2F, 0x00, 0x16, 0x00, 0x02, 0, 0, 0},           // 2 entries
      {0x2F, 0x00, 0x14, 0x02, 0x01, 0, 0, 0},           // transmission type 1: every SYNC
      {0x23, 0x00, 0x14, 0x01, 0x01, 0x02, 0x00, 0x00},  // RPDO1 0x201 valid
      {0x23, 0x00, 0x18, 0x01, 0x81, 0x01, 0x00, 0x80},  // TPDO1 0x181 invalid while mapping
      {0x2F, 0x00, 0x1A, 0x00, 0x00, 0, 0, 0},
      {0x23, 0x00, 0x1A, 0x01, 0x10, 0x00, 0x41, 0x60},  // 0x6041:00, 16 bit (statusword)
      {0x23, 0x00, 0x1A, 0x02, 0x20, 0x00, 0x64, 0x60},  // 0x6064:00, 32 bit (position actual)
      {0x2F, 0x00, 0x1A, 0x00, 0x02, 0, 0, 0},
      {0x2F, 0x00, 0x18, 0x02, 0x01, 0, 0, 0},
      {0x23, 0x00, 0x18, 0x01, 0x81, 0x01, 0x00, 0x00},  // TPDO1 0x181 valid
      {0x23, 0x06, 0x10, 0x00, 0xE8, 0x03, 0x00, 0x00},  // communication cycle 1000 us
      {0x2B, 0x17, 0x10, 0x00, 0x64, 0x00, 0, 0},        // heartbeat 100 ms
      {0x2F, 0x60, 0x60, 0x00, 0x08, 0, 0, 0},           // mode of operation 8 = CSP
      {0x2F, 0xC2, 0x60, 0x01, 0x01, 0, 0, 0},           // interpolation period 1 ...
      {0x2F, 0xC2, 0x60, 0x02, 0xFD, 0, 0, 0},           // ... x 10^-3 s
      {0x23, 0x65, 0x60, 0x00, 0xE8, 0x03, 0x00, 0x00},  // following error window 1000
      {0x2B, 0x5A, 0x60, 0x00, 0x02, 0x00, 0, 0},        // quick stop option 2: ramp, then switch on disabled
      {0x2B, 0x5E, 0x60, 0x00, 0x02, 0x00, 0, 0},        // fault reaction 2: quick-stop ramp
      {0x2B, 0x07, 0x60, 0x00, 0x03, 0x00, 0, 0},        // abort connection 3: quick stop
      {0x23, 0x16, 0x10, 0x01, 0x96, 0x00, 0x7F, 0x00},  // consume node 127's heartbeat, 150 ms
  };
  const auto got = requests();
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(got[i], expected[i]) << "request " << i;
}

TEST_F(ConfiguratorFixture, FastCycleUsesMicrosecondInterpolationPeriod) {
  const auto writes = drive_configuration(1, one_drive(4000));  // 250 us
  auto find = [&](std::uint16_t index, std::uint8_t sub) {
    for (const auto& w : writes)
      if (w.index == index && w.sub == sub) return w.value;
    return 0xFFFFFFFFu;
  };
  EXPECT_EQ(find(0x1006, 0), 250u);
  EXPECT_EQ(find(0x60C2, 1), 250u);
  EXPECT_EQ(find(0x60C2, 2), 0xFAu);  // -6
  EXPECT_THROW(drive_configuration(1, one_drive(3000)), std::invalid_argument);  // 333.3 us
}

TEST_F(ConfiguratorFixture, RefusesADriveWithoutCsp) {
  slave.od[{0x6502, 0}] = {0x01, 0, 0, 0};  // profile position only
  FakeCanopenSlave::Serving serving(slave);
  try {
    DriveConfigurator(sdo, one_drive(1000)).configure(1);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cyclic synchronous position"), std::string::npos) << e.what();
  }
}

TEST_F(ConfiguratorFixture, RefusesANonDriveDevice) {
  slave.od[{0x1000, 0}] = {0x91, 0x01, 0x00, 0x00};  // CiA 401 I/O module
  FakeCanopenSlave::Serving serving(slave);
  EXPECT_THROW(DriveConfigurator(sdo, one_drive(1000)).configure(1), std::runtime_error);
}

TEST_F(ConfiguratorFixture, RejectedModeIsAnErrorNamingTheObject) {
  slave.abort_on[{0x6060, 0}] = 0x06090030;
  FakeCanopenSlave::Serving serving(slave);
  try {
    DriveConfigurator(sdo, one_drive(1000)).configure(1);
    FAIL() << "no error";
  } catch (const SdoError& e) {
    EXPECT_EQ(e.index(), 0x6060);
    EXPECT_EQ(e.abort_code(), 0x06090030u);
  }
}

}  // namespace
}  // namespace nurbsd::hal

namespace nurbsd::hal {
namespace {

TEST_F(ConfiguratorFixture, ReadsTheDrivesVelocityLimitAndCarriesOnWithoutTheOptionalGuards) {
  slave.od[{0x607F, 0}] = {0x40, 0x42, 0x0F, 0x00};  // 1,000,000 counts/s
  // A drive without a heartbeat consumer and abort connection option: configured all the same.
  slave.abort_on[{0x1016, 1}] = 0x06020000;
  slave.abort_on[{0x6007, 0}] = 0x06020000;
  DriveFacts facts;
  {
    FakeCanopenSlave::Serving serving(slave);
    facts = DriveConfigurator(sdo, one_drive(1000)).configure(1);
  }
  EXPECT_EQ(facts.max_velocity_counts_s, 1'000'000u);
  EXPECT_EQ(slave.od.count({0x6065, 0}), 1u) << "the configuration went on past the missing objects";
}

TEST_F(ConfiguratorFixture, MachineFilesChoiceOfReactionsIsWritten) {
  BusConfig c = one_drive(1000);
  c.master_node = 100;
  c.master_heartbeat_timeout_ms = 400;
  c.abort_connection = AbortConnection::fault;
  c.quick_stop_option = 6;
  c.fault_reaction = 1;
  {
    FakeCanopenSlave::Serving serving(slave);
    DriveConfigurator(sdo, c).configure(1);
  }
  EXPECT_EQ(slave.od[(FakeCanopenSlave::Address{0x1016, 1})], (Bytes{0x90, 0x01, 100, 0x00}));
  EXPECT_EQ(slave.od[(FakeCanopenSlave::Address{0x6007, 0})], (Bytes{0x01, 0x00}));
  EXPECT_EQ(slave.od[(FakeCanopenSlave::Address{0x605A, 0})], (Bytes{0x06, 0x00}));
  EXPECT_EQ(slave.od[(FakeCanopenSlave::Address{0x605E, 0})], (Bytes{0x01, 0x00}));
}

}  // namespace
}  // namespace nurbsd::hal
