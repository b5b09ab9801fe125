#include "tools/nurbsd-web/JogHold.hpp"

#include <vector>

#include <spdlog/spdlog.h>

namespace nurbsd::web {

JogHold::JogHold(Send send, Timing timing)
    : send_(std::move(send)), timing_(timing), thread_([this](std::stop_token stop) { keep_alive(stop); }) {}

JogHold::~JogHold() {
  thread_.request_stop();
  changed_.notify_all();
}

RelayResult JogHold::press(const std::string& machine, const std::string& argument) {
  {
    std::lock_guard lock(mutex_);
    if (const auto held = holds_.find(machine); held != holds_.end() && held->second.argument != argument)
      return {true, false, "jog '" + held->second.argument + "' is held (from another browser?): let it go first"};
  }
  const RelayResult first = send_(machine, argument, false);
  if (!first.delivered || !first.accepted) return first;
  {
    std::lock_guard lock(mutex_);
    const auto now = Clock::now();
    holds_[machine] = Hold{argument, now + timing_.lease, now + timing_.keep_alive_every};
    ended_.erase(machine);
    ++generation_;
  }
  changed_.notify_all();
  return first;
}

RelayResult JogHold::renew(const std::string& machine, const std::string& argument) {
  std::lock_guard lock(mutex_);
  const auto held = holds_.find(machine);
  if (held == holds_.end() || held->second.argument != argument) {
    const auto why = ended_.find(machine);
    return {true, false, why != ended_.end() ? why->second : "jog '" + argument + "' is not held: press again"};
  }
  held->second.lease_until = Clock::now() + timing_.lease;
  return {true, true, "held"};
}

void JogHold::release(const std::string& machine) {
  std::lock_guard lock(mutex_);
  if (holds_.erase(machine)) ended_[machine] = "released";
}

void JogHold::keep_alive(std::stop_token stop) {
  std::unique_lock lock(mutex_);
  while (!stop.stop_requested()) {
    const auto now = Clock::now();
    auto wake = now + std::chrono::seconds(1);
    std::vector<std::pair<std::string, std::string>> due;
    for (auto it = holds_.begin(); it != holds_.end();) {
      Hold& h = it->second;
      if (now > h.lease_until) {
        spdlog::info("{}: jog '{}': the browser's hold lapsed: no more keep-alives", it->first, h.argument);
        ended_[it->first] = "the hold lapsed (the browser went quiet): the jog stops";
        it = holds_.erase(it);
        continue;
      }
      if (now >= h.next_keep_alive) {
        due.emplace_back(it->first, h.argument);
        h.next_keep_alive = now + timing_.keep_alive_every;
      }
      wake = std::min({wake, h.next_keep_alive, h.lease_until});
      ++it;
    }
    for (const auto& [machine, argument] : due) {
      lock.unlock();
      const RelayResult r = send_(machine, argument, true);
      lock.lock();
      if (r.delivered && r.accepted) continue;
      const auto held = holds_.find(machine);
      if (held == holds_.end() || held->second.argument != argument) continue;  // released meanwhile
      spdlog::info("{}: jog '{}' no longer kept alive: {}", machine, argument, r.message);
      ended_[machine] = r.message;
      holds_.erase(held);
    }
    if (!due.empty()) continue;
    const auto seen = generation_;
    changed_.wait_until(lock, stop, wake, [&] { return generation_ != seen; });
  }
}

}  // namespace nurbsd::web
