#include "hal/dds/WriterIdentity.hpp"

#include <fmt/format.h>

#include "hal/dds/PeerSubjects.hpp"

namespace nurbsd::hal {

std::string writer_identity(dds_entity_t reader, dds_instance_handle_t publication) {
  dds_builtintopic_endpoint_t* endpoint = dds_get_matched_publication_data(reader, publication);
  if (endpoint == nullptr) return "unknown writer";
  const dds_guid_t participant = endpoint->participant_key;
  dds_builtintopic_free_endpoint(endpoint);
  if (std::string subject = authenticated_subject(participant); !subject.empty()) return subject;
  std::string hex;
  for (unsigned char byte : participant.v) hex += fmt::format("{:02x}", byte);
  return "guid:" + hex;
}

}  // namespace nurbsd::hal
