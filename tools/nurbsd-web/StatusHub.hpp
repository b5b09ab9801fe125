#pragma once
// Fans each machine's status out to every open browser: one bounded queue per subscriber (a
// slow browser loses its oldest events, never stalls the DDS side or the other browsers), and
// the newest event of each machine, so a browser that connects sees every machine at once.
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace nurbsd::web {

class StatusSubscription {
 public:
  static constexpr std::size_t max_queued = 256;

  // Waits up to `timeout` for events; returns those queued (oldest first), empty on timeout.
  std::vector<std::string> wait(std::chrono::milliseconds timeout);
  std::size_t dropped() const;

 private:
  friend class StatusHub;
  void push(const std::string& event);

  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<std::string> queue_;
  std::size_t dropped_ = 0;
};

class StatusHub {
 public:
  // The new subscriber's queue starts with the newest event of every machine.
  std::shared_ptr<StatusSubscription> subscribe();
  // `machine`'s event (JSON text) to every subscriber.
  void publish(const std::string& machine, const std::string& event);
  std::size_t subscribers();

 private:
  std::mutex mutex_;
  std::vector<std::weak_ptr<StatusSubscription>> subscribers_;
  std::map<std::string, std::string> newest_;
};

}  // namespace nurbsd::web
