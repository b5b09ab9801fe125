#pragma once
// The daemon's end of nurbsd_v2_command / nurbsd_v2_reply for one machine (its partition).
// Every command of its machine is answered with exactly one reply carrying the command's id and
// the sender the middleware authenticated, except a repeat of an id already answered (dropped).
// Before the handler sees a command it must be well formed and pass CommandAdmission (fresh, not
// a repeat, within its sender's rate). abort and pause go first: taken through a query condition
// of their own before every batch of other commands, and a call serves for a bounded time only.
#include <chrono>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "hal/dds/CommandAdmission.hpp"
#include "hal/dds/DdsDomain.hpp"
#include "hal/dds/DdsReader.hpp"
#include "hal/dds/DdsSamples.hpp"
#include "hal/dds/RetiredContractNotice.hpp"

namespace nurbsd::hal {

struct Verdict {
  bool accepted = false;
  std::string message;
};

class DdsCommandChannel {
 public:
  using Handler = std::function<Verdict(const CommandSample&)>;

  DdsCommandChannel(const DdsDomain& domain, std::string machine, AdmissionLimits limits = {});

  // Blocks until a command may be waiting or `timeout` passed.
  void wait(std::chrono::nanoseconds timeout);
  // Answers the waiting commands of this machine, for about `budget` at most (the daemon's loop
  // has a status to publish and a job to poll); returns how many it answered.
  std::size_t serve(const Handler& handle, std::chrono::milliseconds budget = std::chrono::milliseconds(20));

  struct Counts {
    std::uint64_t answered = 0, stale = 0, duplicate = 0, rate_limited = 0, malformed = 0;
  };
  const Counts& counts() const { return counts_; }

 private:
  struct Waiting {
    CommandSample command;
    dds_time_t written = 0;
  };
  Verdict admit_and_handle(const CommandSample& command, dds_time_t written, const Handler& handle, bool& answer);
  void reply(const CommandSample& command, const Verdict& verdict);
  void take_into_waiting(dds_entity_t from, std::size_t max);

  std::string machine_;
  DdsReader reader_;
  dds_entity_t stops_ = 0;  // query condition on reader_: abort and pause
  DdsEntity writer_;
  CommandAdmission admission_;
  std::unique_ptr<RetiredContractNotice> v1_notice_;  // insecure domains only
  std::vector<Waiting> waiting_;
  Counts counts_;
};

}  // namespace nurbsd::hal
