#pragma once
// E-stop ahead of every queue: a reader of its own on nurbsd_v2_command, served by a thread of its
// own, that calls `trip` for every "estop" of this machine as soon as it arrives, whatever the
// daemon's command thread is busy with (a long LOAD, a planning wait). The command thread still
// answers the same command in its turn (one reply per command) and latches the fault.
#include <functional>
#include <string>
#include <thread>

#include "hal/dds/CommandAdmission.hpp"
#include "hal/dds/DdsDomain.hpp"
#include "hal/dds/DdsReader.hpp"

namespace nurbsd::hal {

class DdsEmergencyStopListener {
 public:
  // `trip` runs on the listener's thread; it must be thread-safe and return at once.
  DdsEmergencyStopListener(const DdsDomain& domain, std::string machine, std::function<void()> trip);
  ~DdsEmergencyStopListener();
  DdsEmergencyStopListener(const DdsEmergencyStopListener&) = delete;
  DdsEmergencyStopListener& operator=(const DdsEmergencyStopListener&) = delete;

 private:
  void run(std::stop_token stop);

  std::string machine_;
  DdsReader reader_;
  std::function<void()> trip_;
  CommandAdmission admission_;  // its own: a stale or replayed e-stop trips nothing here either
  std::jthread thread_;
};

}  // namespace nurbsd::hal
