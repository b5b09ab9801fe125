#pragma once
// The `name` of a machine file: the DDS key the daemon answers to, and the name in its logs.
#include <filesystem>
#include <string>

namespace nurbsd::daemon {

// Throws std::runtime_error naming the file, the key and what was expected.
std::string read_machine_name(const std::filesystem::path& machine_file);

// Empty when `name` is 1..64 letters, digits, '-', '_' or '.'; else what is wrong.
std::string machine_name_problem(const std::string& name);

}  // namespace nurbsd::daemon
