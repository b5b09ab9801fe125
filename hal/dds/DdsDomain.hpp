#pragma once
// One DDS participant with the three nurbsd topics (contract v2, nurbsd.idl) and their QoS:
//   nurbsd_v2_command  reliable, volatile, keep-all   (a late daemon must never run an old command)
//   nurbsd_v2_reply    reliable, transient-local, keep-last 16 per machine (a reply written before
//                      the daemon matched the asking client's reader still reaches it)
//   nurbsd_v2_status   reliable, transient-local, keep-last 1 per machine
// The machine name is the key of every topic and the partition of every endpoint: the access
// control of a secured domain grants machines as partitions (tools/nurbsd-cell). Readers have
// resource limits, so no peer makes a reader hold more than a bounded number of samples.
// A topic is created when its first endpoint is, so an identity allowed only some topics
// (an observer) never asks for the others.
#include <string>
#include <vector>

#include "hal/dds/DdsEntity.hpp"
#include "hal/dds/DdsSecurity.hpp"

namespace nurbsd::hal {

using Partitions = std::vector<std::string>;

class DdsDomain {
 public:
  // Throws std::runtime_error naming the failed step. DDS_DOMAIN_DEFAULT takes the domain from
  // CYCLONEDDS_URI (or 0).
  DdsDomain(dds_domainid_t domain, const DdsSecurity& security);

  dds_entity_t participant() const { return participant_.get(); }
  const DdsSecurity& security() const { return security_; }

  dds_entity_t make_command_reader(const std::string& machine) const;
  dds_entity_t make_command_writer(const std::string& machine) const;
  dds_entity_t make_reply_reader(const Partitions& machines) const;
  dds_entity_t make_reply_writer(const std::string& machine) const;
  dds_entity_t make_status_reader(const Partitions& machines) const;
  dds_entity_t make_status_writer(const std::string& machine) const;

  // How many commands a daemon's reader holds before a writer must wait (reliable flow control).
  static constexpr int command_reader_samples = 256;

 private:
  dds_entity_t command_topic() const;
  dds_entity_t reply_topic() const;
  dds_entity_t status_topic() const;

  DdsSecurity security_;
  DdsEntity participant_;
  mutable dds_entity_t command_topic_ = 0;
  mutable dds_entity_t reply_topic_ = 0;
  mutable dds_entity_t status_topic_ = 0;
};

// Throws std::runtime_error "<what>: <dds error>" when `result` is a DDS error code.
dds_return_t dds_check(dds_return_t result, const std::string& what);

// Copies at most max_chars + 1 bytes, so an oversized peer string fails its length check
// without being copied whole.
std::string bounded_copy(const char* text, std::size_t max_chars);

}  // namespace nurbsd::hal
