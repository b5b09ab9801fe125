#pragma once
// The daemon side of the DDS wrapper in a thread, without the job logic: answers commands with
// a given handler and publishes an idle status every 20 ms. For channel tests and benchmarks,
// insecure (in one process, on loopback).
#include <atomic>
#include <chrono>
#include <string>
#include <thread>

#include "hal/dds/DdsCommandChannel.hpp"
#include "hal/dds/DdsDomain.hpp"
#include "hal/dds/DdsStatusPublisher.hpp"

namespace nurbsd::hal {

// A daemon side in a thread: answers commands with `handler` and publishes status every 20 ms.
class DdsTestDaemon {
 public:
  DdsTestDaemon(dds_domainid_t domain, std::string machine, DdsCommandChannel::Handler handler,
                const DdsSecurity& security = DdsSecurity::insecure(), AdmissionLimits limits = {})
      : dds_(domain, security), channel_(dds_, machine, limits), status_(dds_, machine), handler_(std::move(handler)) {
    thread_ = std::thread([this] {
      StatusSample s;
      s.state = "idle";
      while (!stop_.load()) {
        channel_.wait(std::chrono::milliseconds(20));
        channel_.serve(handler_);
        status_.publish(s);
      }
    });
  }
  ~DdsTestDaemon() {
    stop_.store(true);
    thread_.join();
  }

 private:
  DdsDomain dds_;
  DdsCommandChannel channel_;
  DdsStatusPublisher status_;
  DdsCommandChannel::Handler handler_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace nurbsd::hal
