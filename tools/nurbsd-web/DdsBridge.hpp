#pragma once
// nurbsd-web's DDS side, a client like nurbsctl: follows every machine's status on the domain
// into the StatusHub (a machine silent for `silence` is published as "no daemon", so the page
// shows a daemon restart and follows the new one), and relays the page's commands to a machine
// through one DdsMachineClient per machine, each command answered by the daemon's own reply.
// A client follows one daemon; when another one now writes the machine's status (a restarted
// daemon, a new GUID on an insecure domain), the relay starts a client for that one.
// An e-stop never waits behind another command of this pendant (a long LOAD, a jog's keep-alive):
// it goes out on a client of its own, made as soon as the machine is heard, as the daemon reads
// it on a reader of its own.
#include <array>
#include <atomic>
#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "hal/dds/DdsDomain.hpp"
#include "hal/dds/DdsMachineClient.hpp"
#include "hal/dds/DdsSamples.hpp"
#include "tools/nurbsd-web/StatusHub.hpp"

namespace nurbsd::web {

struct RelayResult {
  bool delivered = false;  // false: no daemon answered
  bool accepted = false;
  std::string message;
};

class DdsBridge {
 public:
  DdsBridge(const hal::DdsDomain& domain, StatusHub& hub, std::string client_name,
            std::chrono::milliseconds silence = std::chrono::milliseconds(1500));
  ~DdsBridge();
  DdsBridge(const DdsBridge&) = delete;
  DdsBridge& operator=(const DdsBridge&) = delete;

  // `log_accepted` false: only a refusal is logged (a continuous jog's keep-alives, 25 a second).
  RelayResult relay(const std::string& machine, const std::string& verb, const std::string& argument,
                    std::chrono::milliseconds timeout, bool log_accepted = true);
  // The machine's newest status, when it is on the domain now.
  std::optional<hal::StatusSample> status(const std::string& machine);

 private:
  struct Machine {
    hal::StatusSample status;
    std::string daemon;  // who wrote it (see hal::ReceivedStatus::daemon)
    std::chrono::steady_clock::time_point heard;
    bool present = false;
  };
  struct Channel {
    std::mutex mutex;  // one command at a time per channel, as from one nurbsctl
    std::unique_ptr<hal::DdsMachineClient> client;
  };
  struct Relay {
    Channel commands;
    Channel estop;
  };

  void follow_status();
  std::string daemon_of(const std::string& machine);
  std::shared_ptr<Relay> relay_of(const std::string& machine);
  // The e-stop channel's client made ahead of the first e-stop (discovery takes a while).
  void prepare_estop(const std::string& machine);
  // The channel's client, following the daemon that writes the machine's status now.
  hal::DdsMachineClient& client_of(Channel& channel, const std::string& machine);

  const hal::DdsDomain& domain_;
  StatusHub& hub_;
  std::string client_name_;
  std::chrono::milliseconds silence_;
  std::mutex machines_mutex_;
  std::map<std::string, Machine> machines_;
  std::mutex relays_mutex_;
  std::map<std::string, std::shared_ptr<Relay>> relays_;
  std::atomic<bool> stop_{false};
  std::thread follower_;
};

// The page's view of one status sample (and of a machine that went silent).
std::string status_event(const hal::StatusSample& status, bool present);

}  // namespace nurbsd::web
