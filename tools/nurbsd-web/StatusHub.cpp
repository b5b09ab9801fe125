#include "tools/nurbsd-web/StatusHub.hpp"

#include <algorithm>

namespace nurbsd::web {

std::vector<std::string> StatusSubscription::wait(std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  ready_.wait_for(lock, timeout, [this] { return !queue_.empty(); });
  std::vector<std::string> events(std::make_move_iterator(queue_.begin()), std::make_move_iterator(queue_.end()));
  queue_.clear();
  return events;
}

std::size_t StatusSubscription::dropped() const {
  std::lock_guard lock(mutex_);
  return dropped_;
}

void StatusSubscription::push(const std::string& event) {
  {
    std::lock_guard lock(mutex_);
    if (queue_.size() >= max_queued) {
      queue_.pop_front();
      ++dropped_;
    }
    queue_.push_back(event);
  }
  ready_.notify_one();
}

std::shared_ptr<StatusSubscription> StatusHub::subscribe() {
  auto subscription = std::make_shared<StatusSubscription>();
  std::lock_guard lock(mutex_);
  for (const auto& [machine, event] : newest_) subscription->push(event);
  subscribers_.push_back(subscription);
  return subscription;
}

void StatusHub::publish(const std::string& machine, const std::string& event) {
  std::vector<std::shared_ptr<StatusSubscription>> live;
  {
    std::lock_guard lock(mutex_);
    newest_[machine] = event;
    std::erase_if(subscribers_, [](const auto& weak) { return weak.expired(); });
    for (const auto& weak : subscribers_)
      if (auto s = weak.lock()) live.push_back(std::move(s));
  }
  for (const auto& s : live) s->push(event);
}

std::size_t StatusHub::subscribers() {
  std::lock_guard lock(mutex_);
  std::erase_if(subscribers_, [](const auto& weak) { return weak.expired(); });
  return subscribers_.size();
}

}  // namespace nurbsd::web
