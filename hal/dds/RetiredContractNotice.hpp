#pragma once
// Tells a client of the retired contract v1 why nobody answers it any more: every v1 command for
// this machine (topic nurbsd_command, default partition) gets one v1 reply refusing it and naming
// v2. Only on an insecure domain: on a secured one a v1 client has no identity and joins nothing.
#include <cstddef>
#include <string>

#include "hal/dds/DdsDomain.hpp"
#include "hal/dds/DdsReader.hpp"

namespace nurbsd::hal {

class RetiredContractNotice {
 public:
  RetiredContractNotice(const DdsDomain& domain, std::string machine);
  // Answers the v1 commands waiting; returns how many.
  std::size_t serve();

  static constexpr const char* message =
      "refused: this nurbsd speaks DDS contract v2 (topics nurbsd_v2_command, nurbsd_v2_reply, nurbsd_v2_status, "
      "bounded strings, one partition per machine): upgrade the client";

 private:
  std::string machine_;
  DdsEntity command_topic_;
  DdsEntity reply_topic_;
  DdsReader reader_;
  DdsEntity writer_;
};

}  // namespace nurbsd::hal
