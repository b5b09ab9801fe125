#pragma once
// Every SYNC, RPDO1 and TPDO1 on a simulated segment, in order, as an independent node sees them:
// what the master sent each drive (controlword, CSP target) and what each drive answered.
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "hal/CanBus.hpp"
#include "hal/CspPdo.hpp"
#include "hal/LittleEndian.hpp"

namespace nurbsd::daemon::test {

class BusRecorder {
 public:
  struct Cycle {
    std::map<int, std::uint16_t> controlword;  // node -> sent after this SYNC's predecessor... (RPDO1)
    std::map<int, std::int32_t> target;
    std::map<int, std::uint16_t> statusword;   // TPDO1 answering this SYNC
  };
  explicit BusRecorder(std::shared_ptr<nurbsd::hal::CanBus> bus) : bus_(std::move(bus)) {
    thread_ = std::jthread([this](std::stop_token stop) {
      nurbsd::hal::CanFrame f;
      while (!stop.stop_requested()) {
        if (!bus_->wait_readable(2'000'000)) continue;
        std::lock_guard lock(mutex_);
        while (bus_->receive(f)) take(f);
      }
    });
  }
  ~BusRecorder() { thread_.request_stop(); }
  std::vector<Cycle> cycles() {
    std::lock_guard lock(mutex_);
    return cycles_;
  }

 private:
  // Cycle k: the TPDOs after SYNC k, then the RPDOs the master sends after SYNC k+1... kept per
  // SYNC: a frame belongs to the last SYNC seen before it.
  void take(const nurbsd::hal::CanFrame& f) {
    if (f.id == 0x080) {
      cycles_.emplace_back();
      return;
    }
    if (cycles_.empty()) return;
    if (f.id > 0x200 && f.id < 0x280 && f.dlc >= 6) {
      cycles_.back().controlword[int(f.id - 0x200)] = nurbsd::hal::le::get<std::uint16_t>(&f.data[0]);
      cycles_.back().target[int(f.id - 0x200)] = nurbsd::hal::le::get<std::int32_t>(&f.data[2]);
    } else if (auto t = nurbsd::hal::decode_tpdo1(f)) {
      cycles_.back().statusword[t->node] = t->statusword;
    }
  }
  std::shared_ptr<nurbsd::hal::CanBus> bus_;
  std::mutex mutex_;
  std::vector<Cycle> cycles_;
  std::jthread thread_;
};

}  // namespace nurbsd::daemon::test
