#pragma once
// How a participant proves who it is on a secured nurbsd domain: an identity folder made by
// tools/nurbsd-cell (certificate, key, CAs, signed governance and permissions), handed to Cyclone
// DDS as the standard dds.sec.* participant properties; or, only when asked for by name
// (--insecure), no security at all.
#include <filesystem>
#include <string>
#include <vector>

#include <dds/dds.h>

namespace nurbsd::hal {

class DdsSecurity {
 public:
  // No authentication, no access control, no encryption: tests and benches that say why.
  static DdsSecurity insecure();
  // Throws std::runtime_error naming the missing or unreadable file.
  static DdsSecurity from_identity(const std::filesystem::path& folder);

  // What a program's command line asked for: an identity folder, or --insecure; neither (or both)
  // throws std::runtime_error saying how to get an identity. `program` names the asker.
  static DdsSecurity from_command_line(const std::string& program, const std::string& identity, bool insecure);

  bool secure() const { return !folder_.empty(); }
  // Sets the dds.sec.* properties on a participant's QoS (nothing when insecure).
  void apply(dds_qos_t* participant_qos) const;
  // "CN=...,O=...,C=..." as the permissions grant names it; empty when insecure.
  const std::string& subject() const { return subject_; }
  // The machines (partitions) this identity's permissions let it read status of: {"*"} for every
  // one (an observer, or an insecure participant).
  const std::vector<std::string>& machines() const { return machines_; }
  // For the log: "identity CN=..." or "INSECURE (no authentication, access control or encryption)".
  std::string describe() const;

 private:
  std::filesystem::path folder_;
  std::string subject_;
  std::vector<std::string> machines_{"*"};
};

}  // namespace nurbsd::hal
