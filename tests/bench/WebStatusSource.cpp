// The daemon's side of the web pendant's status latency (tests/bench/web_status_latency.py): publishes
// a status every interval, insecure, with its publish time (CLOCK_MONOTONIC, ns) in `cycles`, so that a
// client reading the pendant's event stream on the same host takes the latency from DDS sample to
// browser event without a clock of its own on the path.
//   web_status_source DOMAIN MACHINE COUNT INTERVAL_MS
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>

#include "hal/dds/DdsDomain.hpp"
#include "hal/dds/DdsSecurity.hpp"
#include "hal/dds/DdsStatusPublisher.hpp"

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: web_status_source DOMAIN MACHINE COUNT INTERVAL_MS\n");
    return 2;
  }
  using namespace nurbsd::hal;
  const auto domain = static_cast<dds_domainid_t>(std::atoi(argv[1]));
  const long count = std::atol(argv[3]);
  const auto interval = std::chrono::milliseconds(std::atol(argv[4]));
  DdsDomain dds(domain, DdsSecurity::insecure());
  DdsStatusPublisher publisher(dds, argv[2]);
  StatusSample status;
  status.state = "running";
  auto next = std::chrono::steady_clock::now();
  for (long i = 0; i < count; ++i) {
    status.line = static_cast<std::int32_t>(i);
    status.cycles = static_cast<std::uint64_t>(
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count());
    if (const std::string why = publisher.publish(status); !why.empty()) {
      std::fprintf(stderr, "web_status_source: %s\n", why.c_str());
      return 1;
    }
    next += interval;
    std::this_thread::sleep_until(next);
  }
  return 0;
}
