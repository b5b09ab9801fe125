#include "tools/nurbs-drive-sim/SimulatedIoNode.hpp"

#include <span>
#include <string>

#include "tools/nurbs-drive-sim/DriveDictionary.hpp"

namespace nurbsd::drive_sim {

namespace {
using T = DataType;
using A = Access;
}  // namespace

void add_io_objects(ObjectDictionary& od) {
  namespace o = object;
  od.add_object(o::device_type, "Device type", ObjectCode::var);
  od.add_entry(o::device_type, 0, "Device type", T::unsigned32, A::ro, kIoDeviceType);
  od.add_object(o::error_register, "Error register", ObjectCode::var);
  od.add_entry(o::error_register, 0, "Error register", T::unsigned8, A::ro, 0, true);
  od.add_object(0x1008, "Manufacturer device name", ObjectCode::var);
  od.add_text(0x1008, 0, "Manufacturer device name", A::const_, "nurbsd I/O simulator");
  od.add_object(o::producer_heartbeat_time, "Producer heartbeat time", ObjectCode::var);
  od.add_entry(o::producer_heartbeat_time, 0, "Producer heartbeat time", T::unsigned16, A::rw, 0);
  od.add_object(o::identity, "Identity object", ObjectCode::record);
  od.add_entry(o::identity, 0, "Highest sub-index supported", T::unsigned8, A::const_, 4);
  od.add_entry(o::identity, 1, "Vendor-ID", T::unsigned32, A::ro, 0);
  od.add_entry(o::identity, 2, "Product code", T::unsigned32, A::ro, 0x0000'0401);
  od.add_entry(o::identity, 3, "Revision number", T::unsigned32, A::ro, 0x0001'0000);
  od.add_entry(o::identity, 4, "Serial number", T::unsigned32, A::ro, 0, false, true);
  od.add_object(io_object::read_inputs, "Read input 8-bit", ObjectCode::array);
  od.add_entry(io_object::read_inputs, 0, "Highest sub-index supported", T::unsigned8, A::const_, 1);
  od.add_entry(io_object::read_inputs, 1, "Read input 1h to 8h", T::unsigned8, A::ro, 0, true);
  od.add_object(io_object::write_outputs, "Write output 8-bit", ObjectCode::array);
  od.add_entry(io_object::write_outputs, 0, "Highest sub-index supported", T::unsigned8, A::const_, 1);
  od.add_entry(io_object::write_outputs, 1, "Write output 1h to 8h", T::unsigned8, A::rw, 0, true);
}

SimulatedIoNode::SimulatedIoNode(std::uint8_t node_id, hal::CanBus& bus, DriveRecorder* recorder)
    : bus_(bus), recorder_(recorder), dictionary_(node_id), sdo_(dictionary_), nmt_(node_id) {
  add_io_objects(dictionary_);
  // CiA 401's predefined mapping: RPDO1 the outputs, TPDO1 the inputs, both on change (255).
  rpdo_ = std::make_unique<PdoMapping>(dictionary_, PdoDirection::receive, 0,
                                       PdoDefaults{true, 255, {0x6200'0108}});
  tpdo_ = std::make_unique<PdoMapping>(dictionary_, PdoDirection::transmit, 0,
                                       PdoDefaults{false, 255, {0x6000'0108}});
  dictionary_.find(io_object::write_outputs, 1)->on_written = [this] { outputs_written(); };
  dictionary_.find(object::producer_heartbeat_time, 0)->on_written = [this] { nmt_.restart_heartbeat(now_ns_); };
}

void SimulatedIoNode::outputs_written() {
  if (recorder_ && outputs() != recorded_)
    recorder_->record({node_id(), 0, now_ns_, 0, 0, 0}, "outputs", std::to_string(outputs()));
  recorded_ = outputs();
}

void SimulatedIoNode::power_on(std::int64_t now_ns) {
  now_ns_ = now_ns;
  bus_.send(nmt_.boot(now_ns));
}

void SimulatedIoNode::reset(NmtReset kind, std::int64_t now_ns) {
  dictionary_.restore_defaults(kind == NmtReset::application ? 0x0000 : 0x1000,
                               kind == NmtReset::application ? 0xFFFF : 0x1FFF);
  rpdo_->reload();
  tpdo_->reload();
  sdo_.reset();
  outputs_written();
  bus_.send(nmt_.boot(now_ns));
}

void SimulatedIoNode::handle(const hal::CanFrame& frame, std::int64_t now_ns) {
  now_ns_ = now_ns;
  if (frame.error || frame.extended || frame.remote) return;
  if (frame.id == 0x000) {
    if (const NmtReset kind = nmt_.handle(frame); kind != NmtReset::none) reset(kind, now_ns);
    return;
  }
  if (nmt_.state() == NmtState::stopped) return;
  if (frame.id == sdo_.request_id()) {
    if (auto answer = sdo_.handle(frame, now_ns)) bus_.send(*answer);
    return;
  }
  if (nmt_.state() == NmtState::operational && rpdo_->valid() && rpdo_->cob_id() == frame.id)
    rpdo_->unpack(std::span<const std::uint8_t>(frame.data.data(), frame.dlc));
}

void SimulatedIoNode::tick(std::int64_t now_ns) {
  now_ns_ = now_ns;
  const auto period_ms = std::uint16_t(dictionary_.get(object::producer_heartbeat_time, 0));
  if (auto heartbeat = nmt_.heartbeat(now_ns, period_ms)) bus_.send(*heartbeat);
  if (auto timed_out = sdo_.tick(now_ns)) bus_.send(*timed_out);
}

}  // namespace nurbsd::drive_sim
