#include "hal/dds/PeerSubjects.hpp"

#include <array>
#include <cstring>
#include <deque>
#include <map>
#include <mutex>

namespace nurbsd::hal {

namespace {

using Prefix = std::array<unsigned char, 12>;
constexpr std::size_t max_subjects = 4096;

struct Table {
  std::mutex mutex;
  std::map<Prefix, std::string> subjects;
  std::deque<Prefix> order;  // oldest first, to forget when full
};

Table& table() {
  static Table t;
  return t;
}

}  // namespace

std::string authenticated_subject(const dds_guid_t& participant) {
  Prefix prefix;
  std::memcpy(prefix.data(), participant.v, prefix.size());
  Table& t = table();
  const std::lock_guard lock(t.mutex);
  const auto found = t.subjects.find(prefix);
  return found == t.subjects.end() ? std::string{} : found->second;
}

std::size_t authenticated_subjects() {
  Table& t = table();
  const std::lock_guard lock(t.mutex);
  return t.subjects.size();
}

}  // namespace nurbsd::hal

extern "C" void nurbsd_record_peer_subject(const unsigned char* prefix_bytes, const char* subject) {
  using namespace nurbsd::hal;
  Prefix prefix;
  std::memcpy(prefix.data(), prefix_bytes, prefix.size());
  Table& t = table();
  const std::lock_guard lock(t.mutex);
  if (t.subjects.insert_or_assign(prefix, subject).second) t.order.push_back(prefix);
  while (t.subjects.size() > max_subjects) {
    t.subjects.erase(t.order.front());
    t.order.pop_front();
  }
}
