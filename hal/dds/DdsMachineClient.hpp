#pragma once
// A client's end of one machine: sends commands, waits for the reply with the same id, follows
// the machine's status. Used by nurbsctl; a cell controller keeps one per machine.
#include <chrono>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "hal/dds/DdsDomain.hpp"
#include "hal/dds/DdsReader.hpp"
#include "hal/dds/DdsSamples.hpp"
#include "hal/dds/DdsStatusReader.hpp"

namespace nurbsd::hal {

class DdsMachineClient {
 public:
  // `daemon_identity`: the daemon to follow (its certificate subject); empty: the first one heard.
  DdsMachineClient(const DdsDomain& domain, std::string machine, std::string client,
                   std::string daemon_identity = {});

  // Waits until this machine's daemon has been heard (its status) and our command writer and
  // reply reader are matched with that same daemon, so that a command sent now reaches it.
  bool wait_for_daemon(std::chrono::milliseconds timeout);
  // Sends one command and waits for its reply; nullopt when none came within `timeout`. The
  // command's lifetime is `timeout`: the daemon refuses it as stale rather than act on it after
  // we gave up.
  std::optional<ReplySample> request(const std::string& verb, const std::string& argument,
                                     std::chrono::milliseconds timeout);
  // Waits up to `timeout` for newer status of this machine; returns every one that came, oldest
  // first (each state a job passed through is there), empty when none came.
  std::vector<StatusSample> take_status(std::chrono::milliseconds timeout);
  // The newest of take_status(timeout); nullopt when none came.
  std::optional<StatusSample> next_status(std::chrono::milliseconds timeout);
  const std::optional<StatusSample>& last_status() const { return last_status_; }
  // The daemon followed: its authenticated identity; empty until one was heard.
  const std::string& daemon_identity() const { return daemon_identity_; }

 private:
  bool matched_with_daemon() const;

  std::string machine_;
  std::string client_;
  std::uint64_t next_id_;
  DdsStatusReader status_reader_;
  DdsEntity command_writer_;
  DdsReader reply_reader_;
  std::optional<StatusSample> last_status_;
  std::optional<dds_guid_t> daemon_;
  std::string daemon_identity_;
  std::set<std::string> warned_about_;
};

}  // namespace nurbsd::hal
