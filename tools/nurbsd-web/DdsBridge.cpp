#include "tools/nurbsd-web/DdsBridge.hpp"

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "hal/dds/DdsStatusReader.hpp"

namespace nurbsd::web {

namespace {

using Clock = std::chrono::steady_clock;

double wall_ms() {
  return std::chrono::duration<double, std::milli>(std::chrono::system_clock::now().time_since_epoch()).count();
}

}  // namespace

std::string status_event(const hal::StatusSample& s, bool present) {
  nlohmann::json j = {
      {"type", "status"},
      {"machine", s.machine},
      {"present", present},
      {"state", present ? s.state : std::string("no daemon")},
      {"program", s.program},
      {"line", s.line},
      {"progress", s.progress},
      {"position", s.position},
      {"joints", s.joints},
      {"feed_mm_s", s.feed_mm_s},
      {"feed_override", s.feed_override},
      {"cycles", s.cycles},
      {"overruns", s.overruns},
      {"max_cycle_us", s.max_cycle_us},
      {"error", s.error},
      {"homed", s.homed},
      {"not_homed", s.not_homed},
      {"optional_stop", s.optional_stop},
      {"spindle_override", s.spindle_override},
      {"tool", s.tool},
      {"sent_ms", wall_ms()},  // lets the page measure the relay's latency
  };
  // The daemon's strings were length-checked by DdsStatusReader; replace any invalid UTF-8 rather than throw.
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

DdsBridge::DdsBridge(const hal::DdsDomain& domain, StatusHub& hub, std::string client_name,
                     std::chrono::milliseconds silence)
    : domain_(domain), hub_(hub), client_name_(std::move(client_name)), silence_(silence) {
  follower_ = std::thread([this] { follow_status(); });
}

DdsBridge::~DdsBridge() {
  stop_.store(true);
  follower_.join();
}

void DdsBridge::follow_status() {
  hal::DdsStatusReader reader(domain_, domain_.security().machines());
  while (!stop_.load()) {
    std::vector<hal::ReceivedStatus> taken;
    try {
      taken = reader.take(std::chrono::milliseconds(100));
    } catch (const std::exception& e) {
      spdlog::error("reading status: {}", e.what());
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      continue;
    }
    const auto now = Clock::now();
    for (hal::ReceivedStatus& r : taken) {
      bool appeared = false;
      {
        std::lock_guard lock(machines_mutex_);
        Machine& m = machines_[r.status.machine];
        if (!m.present) spdlog::info("machine '{}' is on the domain ({})", r.status.machine, r.status.state);
        appeared = !m.present || m.daemon != r.daemon;
        m.status = r.status;
        m.daemon = r.daemon;
        m.heard = now;
        m.present = true;
      }
      hub_.publish(r.status.machine, status_event(r.status, true));
      if (appeared) prepare_estop(r.status.machine);
    }
    std::vector<hal::StatusSample> gone;
    {
      std::lock_guard lock(machines_mutex_);
      for (auto& [name, m] : machines_) {
        if (m.present && now - m.heard > silence_) {
          m.present = false;
          gone.push_back(m.status);
        }
      }
    }
    for (const hal::StatusSample& s : gone) {
      spdlog::warn("machine '{}': no status for {} ms: no daemon", s.machine, silence_.count());
      hub_.publish(s.machine, status_event(s, false));
    }
  }
}

std::optional<hal::StatusSample> DdsBridge::status(const std::string& machine) {
  std::lock_guard lock(machines_mutex_);
  const auto it = machines_.find(machine);
  if (it == machines_.end() || !it->second.present) return std::nullopt;
  return it->second.status;
}

std::string DdsBridge::daemon_of(const std::string& machine) {
  std::lock_guard lock(machines_mutex_);
  const auto it = machines_.find(machine);
  return it == machines_.end() || !it->second.present ? std::string() : it->second.daemon;
}

std::shared_ptr<DdsBridge::Relay> DdsBridge::relay_of(const std::string& machine) {
  std::lock_guard lock(relays_mutex_);
  auto& slot = relays_[machine];
  if (!slot) slot = std::make_shared<Relay>();
  return slot;
}

hal::DdsMachineClient& DdsBridge::client_of(Channel& channel, const std::string& machine) {
  const std::string daemon = daemon_of(machine);
  if (channel.client && !daemon.empty() && !channel.client->daemon_identity().empty() &&
      channel.client->daemon_identity() != daemon) {
    spdlog::info("machine '{}': now {} writes its status (was {}): commands go there", machine, daemon,
                 channel.client->daemon_identity());
    channel.client.reset();
  }
  if (!channel.client) channel.client = std::make_unique<hal::DdsMachineClient>(domain_, machine, client_name_);
  return *channel.client;
}

RelayResult DdsBridge::relay(const std::string& machine, const std::string& verb, const std::string& argument,
                             std::chrono::milliseconds timeout, bool log_accepted) {
  const std::shared_ptr<Relay> relay = relay_of(machine);
  Channel& channel = verb == "estop" ? relay->estop : relay->commands;
  std::lock_guard lock(channel.mutex);
  hal::DdsMachineClient& client = client_of(channel, machine);
  // After a daemon restart this follows the new daemon's status until our writer matches it.
  if (!client.wait_for_daemon(timeout)) return {false, false, "no nurbsd for machine '" + machine + "'"};
  const auto reply = client.request(verb, argument, timeout);
  if (!reply) return {false, false, "no reply from nurbsd within " + std::to_string(timeout.count()) + " ms"};
  if (log_accepted || !reply->accepted)
    spdlog::info("{} {} '{}': {} ({})", machine, verb, argument, reply->accepted ? "accepted" : "refused",
                 reply->message);
  return {true, reply->accepted, reply->message};
}

void DdsBridge::prepare_estop(const std::string& machine) {
  const std::shared_ptr<Relay> relay = relay_of(machine);
  std::unique_lock lock(relay->estop.mutex, std::try_to_lock);
  if (!lock.owns_lock()) return;  // an e-stop is on its way: it has its client
  try {
    client_of(relay->estop, machine);
  } catch (const std::exception& e) {
    spdlog::error("machine '{}': the e-stop channel: {}", machine, e.what());
  }
}

}  // namespace nurbsd::web
