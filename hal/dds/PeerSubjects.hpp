#pragma once
// The certificate subjects of remote participants that Cyclone's access control accepted, as
// recorded by nurbsd's access-control shim (hal/dds/security/RecordingAccessControl.cpp) while
// the builtin plugin validated them: the authenticated answer to "who is this participant".
// One table per process, shared by the shim (loaded by Cyclone) and the daemon.
#include <string>

#include <dds/dds.h>

namespace nurbsd::hal {

// Empty when the participant is unknown: not authenticated (an insecure domain) or not yet.
std::string authenticated_subject(const dds_guid_t& participant);

// How many participants are recorded (bounded).
std::size_t authenticated_subjects();

}  // namespace nurbsd::hal

// Called by the shim: `prefix` is the 12-byte GUID prefix of the participant.
extern "C" void nurbsd_record_peer_subject(const unsigned char* prefix, const char* subject);
