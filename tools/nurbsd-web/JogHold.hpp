#pragma once
// A continuous jog held from a browser: the daemon's dead-man wants the same `jog` command at
// least every 120 ms (daemon::JogCommand::keep_alive), which a page cannot promise over HTTP on a
// busy machine. So the browser holds a lease here instead (renewed while the button is down, every
// 80 ms; it lapses `lease` after the last renewal, when the browser stops, hangs or goes away), and
// while it is held nurbsd-web sends the keep-alive to the daemon every `keep_alive_every`, each one a
// DDS command answered by the daemon like any other. The first refusal (a soft limit reached, an
// abort, an e-stop) ends the hold: a lapsed or refused hold is never picked up again, the operator
// presses again. One hold per machine; releasing it from any browser stops it.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <thread>

#include "tools/nurbsd-web/DdsBridge.hpp"

namespace nurbsd::web {

class JogHold {
 public:
  using Clock = std::chrono::steady_clock;
  // Sends one `jog ARGUMENT` to MACHINE, answered by the daemon; `keep_alive`: not the first one.
  using Send = std::function<RelayResult(const std::string& machine, const std::string& argument, bool keep_alive)>;

  struct Timing {
    std::chrono::milliseconds lease{400};             // the browser's dead-man (250 lapsed at a load average of 12)
    std::chrono::milliseconds keep_alive_every{40};   // the daemon's, well inside its 120 ms
  };

  JogHold(Send send, Timing timing);
  ~JogHold();
  JogHold(const JogHold&) = delete;
  JogHold& operator=(const JogHold&) = delete;

  // The button went down: the jog is relayed now, and held if the daemon accepts it.
  RelayResult press(const std::string& machine, const std::string& argument);
  // Still down: the lease is renewed; refused (with why) when the hold has ended meanwhile.
  RelayResult renew(const std::string& machine, const std::string& argument);
  // Up (or abort, e-stop, pause from anywhere): no more keep-alives; the daemon stops the jog on its ramp.
  void release(const std::string& machine);
  const Timing& timing() const { return timing_; }

 private:
  struct Hold {
    std::string argument;
    Clock::time_point lease_until;
    Clock::time_point next_keep_alive;
  };
  void keep_alive(std::stop_token stop);

  Send send_;
  Timing timing_;
  std::mutex mutex_;
  std::condition_variable_any changed_;
  std::map<std::string, Hold> holds_;
  std::uint64_t generation_ = 0;  // a new hold: the keeper looks again
  std::map<std::string, std::string> ended_;  // machine -> why its last hold ended (told on the next renew)
  std::jthread thread_;
};

}  // namespace nurbsd::web
