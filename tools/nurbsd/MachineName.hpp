#pragma once
// The `name` of a machine (from its machine file) is the DDS key the daemon answers to, and the
// name in its logs: it must fit a sample and read plainly.
#include <string>

namespace nurbsd::daemon {

// Empty when `name` is 1..64 letters, digits, '-', '_' or '.'; else what is wrong.
std::string machine_name_problem(const std::string& name);

}  // namespace nurbsd::daemon
