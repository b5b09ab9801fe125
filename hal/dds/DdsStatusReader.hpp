#pragma once
// A client's view of nurbsd_status: every machine's latest status (transient-local, so a new
// reader gets each daemon's current one at once). Malformed samples are dropped and logged.
// Each comes with the identity of the daemon that wrote it, so a client follows one daemon.
#include <chrono>
#include <string>
#include <vector>

#include "hal/dds/DdsDomain.hpp"
#include "hal/dds/DdsReader.hpp"
#include "hal/dds/DdsSamples.hpp"

namespace nurbsd::hal {

struct ReceivedStatus {
  StatusSample status;
  dds_guid_t participant{};  // the daemon's participant, to match its endpoints
  std::string daemon;        // who wrote it: the daemon's authenticated identity (its GUID when insecure)
};

class DdsStatusReader {
 public:
  // Status of `machines` only ({"*"}: all); the access control may allow fewer.
  DdsStatusReader(const DdsDomain& domain, const Partitions& machines);
  // Waits up to `timeout` for status to arrive; returns what arrived since the last call.
  std::vector<ReceivedStatus> take(std::chrono::nanoseconds timeout);

 private:
  DdsReader reader_;
};

bool operator==(const dds_guid_t& a, const dds_guid_t& b);

// The participant of the writer behind a sample read on `reader`; all zero when unknown.
dds_guid_t writer_participant(dds_entity_t reader, dds_instance_handle_t publication);

}  // namespace nurbsd::hal
