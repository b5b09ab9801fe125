#pragma once
// One simulated CiA 401 digital I/O module on a CAN bus: NMT slave with heartbeat, SDO server, eight
// digital outputs (0x6200:01) a master writes over SDO or in RPDO1 (acted on at reception), eight
// digital inputs (0x6000:01, all off: nothing is wired to them). The machine's coolant and M62-M65
// outputs go here; every change of the outputs is recorded.
#include <cstdint>
#include <memory>

#include "hal/CanBus.hpp"
#include "tools/nurbs-drive-sim/DriveRecorder.hpp"
#include "tools/nurbs-drive-sim/NmtSlave.hpp"
#include "tools/nurbs-drive-sim/ObjectDictionary.hpp"
#include "tools/nurbs-drive-sim/PdoMapping.hpp"
#include "tools/nurbs-drive-sim/SdoServer.hpp"

namespace nurbsd::drive_sim {

namespace io_object {
constexpr std::uint16_t read_inputs = 0x6000;
constexpr std::uint16_t write_outputs = 0x6200;
}  // namespace io_object

// CiA 401 device type: profile 401 with digital inputs (bit 16) and outputs (bit 17).
constexpr std::uint32_t kIoDeviceType = 0x0003'0191;

class SimulatedIoNode {
 public:
  // recorder may be null.
  SimulatedIoNode(std::uint8_t node_id, hal::CanBus& bus, DriveRecorder* recorder);
  SimulatedIoNode(const SimulatedIoNode&) = delete;
  SimulatedIoNode& operator=(const SimulatedIoNode&) = delete;

  void power_on(std::int64_t now_ns);
  void handle(const hal::CanFrame& frame, std::int64_t now_ns);
  void tick(std::int64_t now_ns);

  std::uint8_t node_id() const { return dictionary_.node_id(); }
  const ObjectDictionary& dictionary() const { return dictionary_; }
  NmtState nmt_state() const { return nmt_.state(); }
  std::uint8_t outputs() const { return std::uint8_t(dictionary_.get(io_object::write_outputs, 1)); }

 private:
  void reset(NmtReset kind, std::int64_t now_ns);
  void outputs_written();

  hal::CanBus& bus_;
  DriveRecorder* recorder_;
  ObjectDictionary dictionary_;
  std::unique_ptr<PdoMapping> rpdo_;
  std::unique_ptr<PdoMapping> tpdo_;
  SdoServer sdo_;
  NmtSlave nmt_;
  std::int64_t now_ns_ = 0;
  std::uint8_t recorded_ = 0;
};

// The dictionary of the I/O node less its PDO objects (machines/nurbsd-io.eds describes it).
void add_io_objects(ObjectDictionary& dictionary);

}  // namespace nurbsd::drive_sim
