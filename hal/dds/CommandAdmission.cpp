#include "hal/dds/CommandAdmission.hpp"

#include <algorithm>

namespace nurbsd::hal {

bool stops_motion(const std::string& verb) { return verb == "estop" || verb == "abort" || verb == "pause"; }

const char* to_string(Admission admission) {
  switch (admission) {
    case Admission::admit: return "admitted";
    case Admission::stale: return "stale";
    case Admission::duplicate: return "duplicate";
    case Admission::rate_limited: return "rate limited";
  }
  return "?";
}

CommandAdmission::CommandAdmission(AdmissionLimits limits) : limits_(limits) {}

CommandAdmission::Sender& CommandAdmission::sender(const std::string& name, Clock::time_point now) {
  auto found = senders_.find(name);
  if (found == senders_.end()) {
    if (senders_.size() >= limits_.senders) {
      const auto oldest = std::min_element(senders_.begin(), senders_.end(), [](const auto& a, const auto& b) {
        return a.second.last_seen < b.second.last_seen;
      });
      senders_.erase(oldest);
    }
    found = senders_.emplace(name, Sender{limits_.burst, now, {}, {}, 0}).first;
  }
  found->second.last_seen = ++seen_;
  return found->second;
}

Admission CommandAdmission::admit(const std::string& name, const CommandSample& command, Clock::time_point written,
                                  Clock::time_point now) {
  const auto lifetime = command.lifetime_ms == 0
                            ? limits_.default_lifetime
                            : std::min(std::chrono::milliseconds(command.lifetime_ms), limits_.max_lifetime);
  if (now - written > lifetime || written - now > limits_.clock_skew) return Admission::stale;

  Sender& s = sender(name, now);
  if (s.ids.contains(command.id)) return Admission::duplicate;
  s.ids.insert(command.id);
  s.order.push_back(command.id);
  if (s.order.size() > limits_.ids_per_sender) {
    s.ids.erase(s.order.front());
    s.order.pop_front();
  }

  const double elapsed = std::chrono::duration<double>(now - s.refilled).count();
  s.tokens = std::min(limits_.burst, s.tokens + std::max(elapsed, 0.0) * limits_.commands_per_second);
  s.refilled = now;
  if (stops_motion(command.verb)) return Admission::admit;
  if (s.tokens < 1.0) return Admission::rate_limited;
  s.tokens -= 1.0;
  return Admission::admit;
}

}  // namespace nurbsd::hal
