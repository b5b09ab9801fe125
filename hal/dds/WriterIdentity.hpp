#pragma once
// Who wrote a sample, as the middleware knows it: the subject name of the certificate its
// participant authenticated with (DDS Security), else "guid:<participant GUID>" on an insecure
// domain. Never what the sample says about itself.
#include <string>

#include <dds/dds.h>

namespace nurbsd::hal {

// `publication` is the publication handle of a sample read on `reader`.
std::string writer_identity(dds_entity_t reader, dds_instance_handle_t publication);

}  // namespace nurbsd::hal
