#pragma once
// A small scripted CANopen slave for the hal tests, written from the CiA 301 / CiA 402 frame layouts
// independently of the master's code: SDO server (expedited and segmented), NMT slave with boot-up,
// and a CiA 402 drive that answers each SYNC with TPDO1. poll() handles what has arrived; Serving
// runs poll() on a thread for the blocking SDO client.
#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

#include "hal/LoopbackCanBus.hpp"

namespace nurbsd::hal::test {

class FakeCanopenSlave {
 public:
  using Address = std::pair<std::uint16_t, std::uint8_t>;

  FakeCanopenSlave(const std::shared_ptr<LoopbackSegment>& segment, std::uint8_t node)
      : bus_(segment->attach()), node_(node) {}

  // Object dictionary, little-endian bytes.
  std::map<Address, std::vector<std::uint8_t>> od;
  std::map<Address, std::uint32_t> abort_on;  // answer this abort code instead
  bool answer_sdo = true;
  bool drive = false;            // behave as a CiA 402 drive on SYNC / RPDO1
  std::int32_t following_error = 0;  // added to the position it reports
  std::uint16_t fault_code = 0;  // go to Fault with this EMCY at the next SYNC (0: no fault)
  bool quick_stop_by_itself = false;  // at the next SYNC: Quick stop active without a fault (its own input)
  bool mute_tpdo = false;             // answer SYNC without TPDO1
  std::int32_t position_jump = 0;     // added to the position it reports

  void poll() {
    CanFrame f;
    while (bus_->receive(f)) {
      {
        std::lock_guard lock(mutex_);
        received_.push_back(f);
      }
      handle(f);
    }
  }

  std::vector<CanFrame> received() const {
    std::lock_guard lock(mutex_);
    return received_;
  }
  // The data bytes of every SDO request (COB-ID 0x600 + node) it received, in order.
  std::vector<std::vector<std::uint8_t>> sdo_requests() const {
    std::vector<std::vector<std::uint8_t>> out;
    for (const auto& f : received())
      if (f.id == 0x600u + node_) out.emplace_back(f.data.begin(), f.data.end());
    return out;
  }
  void clear_received() {
    std::lock_guard lock(mutex_);
    received_.clear();
  }
  void send(std::uint32_t id, std::vector<std::uint8_t> bytes) {
    CanFrame f;
    f.id = id;
    f.dlc = std::uint8_t(bytes.size());
    for (std::size_t i = 0; i < bytes.size(); ++i) f.data[i] = bytes[i];
    bus_->send(f);
  }
  void send_heartbeat(std::uint8_t state) { send(0x700 + node_, {state}); }
  // Where the motor stands at power-on.
  void set_position(std::int32_t counts) { position_ = pending_target_ = applied_target_ = counts; }
  std::uint16_t statusword() const { return statusword_; }
  std::int32_t position() const { return position_; }
  std::uint8_t nmt_state() const { return nmt_state_; }
  const std::vector<std::int32_t>& targets_on_sync() const { return targets_on_sync_; }

  class Serving {
   public:
    explicit Serving(FakeCanopenSlave& slave) : slave_(slave), thread_([this] {
      while (!stop_) {
        slave_.bus_->wait_readable(1'000'000);
        slave_.poll();
      }
    }) {}
    ~Serving() {
      stop_ = true;
      thread_.join();
    }

   private:
    FakeCanopenSlave& slave_;
    std::atomic<bool> stop_{false};
    std::thread thread_;
  };

 private:
  static std::uint32_t u32(const CanFrame& f, int at) {
    return f.data[at] | f.data[at + 1] << 8 | f.data[at + 2] << 16 | std::uint32_t(f.data[at + 3]) << 24;
  }
  void sdo_reply(std::vector<std::uint8_t> bytes) {
    bytes.resize(8, 0);
    send(0x580 + node_, bytes);
  }
  void sdo_abort(const CanFrame& f, std::uint32_t code) {
    sdo_reply({0x80, f.data[1], f.data[2], f.data[3], std::uint8_t(code), std::uint8_t(code >> 8),
               std::uint8_t(code >> 16), std::uint8_t(code >> 24)});
  }

  void handle(const CanFrame& f) {
    if (f.id == 0x000 && f.dlc == 2 && (f.data[1] == 0 || f.data[1] == node_)) return nmt(f.data[0]);
    if (f.id == 0x600u + node_ && f.dlc == 8) return sdo(f);
    if (f.id == 0x200u + node_ && f.dlc == 6) {
      controlword_ = std::uint16_t(f.data[0] | f.data[1] << 8);
      pending_target_ = std::int32_t(u32(f, 2));
      return;
    }
    if (f.id == 0x080 && f.dlc == 0 && drive && nmt_state_ == 0x05) on_sync();
  }

  void nmt(std::uint8_t command) {
    switch (command) {
      case 0x01: nmt_state_ = 0x05; break;
      case 0x02: nmt_state_ = 0x04; break;
      case 0x80: nmt_state_ = 0x7F; break;
      case 0x81:
      case 0x82:
        nmt_state_ = 0x7F;
        send(0x700 + node_, {0x00});  // boot-up
        break;
    }
  }

  void sdo(const CanFrame& f) {
    if (!answer_sdo) return;
    const std::uint8_t cmd = f.data[0];
    const Address at{std::uint16_t(f.data[1] | f.data[2] << 8), f.data[3]};
    if ((cmd & 0xE0) == 0x80) return;  // client abort
    if ((cmd & 0xE0) == 0x40 || (cmd & 0xE0) == 0x20) {  // initiate upload / download
      if (auto a = abort_on.find(at); a != abort_on.end()) return sdo_abort(f, a->second);
    }
    if ((cmd & 0xE0) == 0x40) {
      auto it = od.find(at);
      if (it == od.end()) return sdo_abort(f, 0x06020000);
      const auto& v = it->second;
      if (v.size() <= 4) {
        std::vector<std::uint8_t> r{std::uint8_t(0x43 | ((4 - v.size()) << 2)), f.data[1], f.data[2], f.data[3]};
        r.insert(r.end(), v.begin(), v.end());
        return sdo_reply(r);
      }
      upload_ = v;
      upload_pos_ = 0;
      toggle_ = 0;
      const auto n = std::uint32_t(v.size());
      return sdo_reply({0x41, f.data[1], f.data[2], f.data[3], std::uint8_t(n), std::uint8_t(n >> 8),
                        std::uint8_t(n >> 16), std::uint8_t(n >> 24)});
    }
    if ((cmd & 0xE0) == 0x60) {  // upload segment
      if ((cmd & 0x10) != toggle_) return sdo_abort(f, 0x05030000);
      const std::size_t n = std::min<std::size_t>(7, upload_.size() - upload_pos_);
      const bool last = upload_pos_ + n == upload_.size();
      std::vector<std::uint8_t> r{std::uint8_t(toggle_ | ((7 - n) << 1) | (last ? 1 : 0))};
      r.insert(r.end(), upload_.begin() + std::ptrdiff_t(upload_pos_), upload_.begin() + std::ptrdiff_t(upload_pos_ + n));
      upload_pos_ += n;
      toggle_ ^= 0x10;
      return sdo_reply(r);
    }
    if ((cmd & 0xE0) == 0x20) {  // initiate download
      if (cmd & 0x02) {
        const std::size_t n = (cmd & 0x01) ? 4 - ((cmd >> 2) & 3) : 4;
        od[at] = std::vector<std::uint8_t>(f.data.begin() + 4, f.data.begin() + 4 + std::ptrdiff_t(n));
      } else {
        download_at_ = at;
        download_.clear();
        toggle_ = 0;
      }
      return sdo_reply({0x60, f.data[1], f.data[2], f.data[3]});
    }
    if ((cmd & 0xE0) == 0x00) {  // download segment
      if ((cmd & 0x10) != toggle_) return sdo_abort(f, 0x05030000);
      const std::size_t n = 7 - ((cmd >> 1) & 7);
      download_.insert(download_.end(), f.data.begin() + 1, f.data.begin() + 1 + std::ptrdiff_t(n));
      if (cmd & 0x01) od[download_at_] = download_;
      sdo_reply({std::uint8_t(0x20 | toggle_)});
      toggle_ ^= 0x10;
    }
  }

  // CiA 402 device control (transitions 2, 3, 4, 7, 9, 10, 11, 12, 15) with the usual statusword values.
  void on_sync() {
    const std::uint16_t cw = controlword_;
    if (fault_code && statusword_ != 0x0218) {
      statusword_ = 0x0218;  // Fault
      send(0x80 + node_, {std::uint8_t(fault_code), std::uint8_t(fault_code >> 8), 0x01, 0, 0, 0, 0, 0});
    } else if (quick_stop_by_itself && statusword_ == 0x0237) {
      statusword_ = 0x0217;
    } else if (statusword_ == 0x0218) {
      if ((cw & 0x80) && !(last_cw_ & 0x80)) statusword_ = 0x0250, fault_code = 0;  // 15
    } else if (!(cw & 0x02)) {
      statusword_ = 0x0250;  // disable voltage: 7, 9, 10, 12
    } else if ((cw & 0x07) == 0x02) {
      statusword_ = statusword_ == 0x0237 || statusword_ == 0x0217 ? 0x0217 : 0x0250;  // quick stop: 11
    } else if ((cw & 0x07) == 0x06) {
      if (statusword_ == 0x0250) statusword_ = 0x0231;  // 2
    } else if ((cw & 0x0F) == 0x07) {
      if (statusword_ == 0x0231) statusword_ = 0x0233;  // 3
    } else if ((cw & 0x0F) == 0x0F) {
      if (statusword_ == 0x0231) statusword_ = 0x0233;
      else if (statusword_ == 0x0233) statusword_ = 0x0237;  // 4
    }
    last_cw_ = cw;
    if (statusword_ == 0x0237) position_ = applied_target_;
    targets_on_sync_.push_back(applied_target_);
    const std::int32_t reported = position_ + following_error + position_jump;
    if (!mute_tpdo) send(0x180 + node_, {std::uint8_t(statusword_), std::uint8_t(statusword_ >> 8), std::uint8_t(reported),
                         std::uint8_t(reported >> 8), std::uint8_t(reported >> 16), std::uint8_t(reported >> 24)});
    applied_target_ = pending_target_;  // an RPDO received after this SYNC acts at the next one
  }

  std::shared_ptr<LoopbackCanBus> bus_;
  std::uint8_t node_;
  mutable std::mutex mutex_;
  std::vector<CanFrame> received_;
  std::uint8_t nmt_state_ = 0x7F;
  std::vector<std::uint8_t> upload_;
  std::size_t upload_pos_ = 0;
  std::uint8_t toggle_ = 0;
  Address download_at_{};
  std::vector<std::uint8_t> download_;
  std::uint16_t controlword_ = 0, last_cw_ = 0;
  std::uint16_t statusword_ = 0x0250;
  std::int32_t position_ = 0, pending_target_ = 0, applied_target_ = 0;
  std::vector<std::int32_t> targets_on_sync_;
};

}  // namespace nurbsd::hal::test
