#pragma once
// What a command must pass before the daemon looks at what it asks: it is fresh (written no
// longer ago than its lifetime, so an action its operator gave up on is not applied late), it
// is not a repeat of one already answered (same sender, same id, within a window), and its
// sender is within its rate. estop, abort and pause are never rate limited: they stop motion.
// Every table here is bounded (senders, ids per sender), so no peer grows the daemon's memory.
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "hal/dds/DdsSamples.hpp"

namespace nurbsd::hal {

struct AdmissionLimits {
  std::chrono::milliseconds default_lifetime{5000};  // a command with lifetime_ms 0
  std::chrono::milliseconds max_lifetime{30000};     // longer lifetimes are cut to this
  std::chrono::milliseconds clock_skew{500};         // source timestamps this far ahead still count
  double commands_per_second = 100.0;                // per sender, sustained
  double burst = 200.0;                              // per sender, at once
  std::size_t ids_per_sender = 4096;                 // de-duplication window
  std::size_t senders = 256;                         // senders remembered (oldest forgotten first)
};

enum class Admission { admit, stale, duplicate, rate_limited };

// True for the verbs that stop motion and go ahead of every other command.
bool stops_motion(const std::string& verb);

class CommandAdmission {
 public:
  using Clock = std::chrono::system_clock;  // source timestamps are wall-clock time

  explicit CommandAdmission(AdmissionLimits limits = {});

  // `sender` names the writer (its authenticated identity, or its GUID on an insecure domain);
  // `written` is the command's source timestamp, `now` the reception time.
  Admission admit(const std::string& sender, const CommandSample& command, Clock::time_point written,
                  Clock::time_point now);

  std::size_t senders_remembered() const { return senders_.size(); }

 private:
  struct Sender {
    double tokens = 0.0;
    Clock::time_point refilled{};
    std::deque<std::uint64_t> order;  // ids, oldest first
    std::unordered_set<std::uint64_t> ids;
    std::uint64_t last_seen = 0;
  };
  Sender& sender(const std::string& name, Clock::time_point now);

  AdmissionLimits limits_;
  std::unordered_map<std::string, Sender> senders_;
  std::uint64_t seen_ = 0;
};

const char* to_string(Admission admission);

}  // namespace nurbsd::hal
