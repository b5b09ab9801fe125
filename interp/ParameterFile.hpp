#pragma once
// The parameters kept from job to job (LinuxCNC's var file): one `number value` pair a line,
// `#` starts a comment. Written so that a crash leaves the old file or the new one, never a
// part: a temporary file in the same folder, flushed to the disk, renamed over the old one.

#include <filesystem>
#include <map>
#include <stdexcept>

namespace nurbsd::interp {

class ParameterFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An absent file is no parameters (a first job). Throws ParameterFileError naming file:line.
std::map<int, double> read_parameter_file(const std::filesystem::path& file);

// Throws ParameterFileError when the file cannot be written; the old one is then intact.
void write_parameter_file(const std::filesystem::path& file, const std::map<int, double>& parameters);

}  // namespace nurbsd::interp
