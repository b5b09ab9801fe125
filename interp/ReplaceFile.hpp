#pragma once
// A file the daemon keeps from job to job (the parameter file, the tool table file) replaced so that
// a crash or a power loss leaves the old file or the new one, never a part: a temporary file in the
// same folder, flushed to the disk, renamed over the old one, the folder flushed after.

#include <filesystem>
#include <stdexcept>
#include <string>

namespace nurbsd::interp {

class ReplaceFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws ReplaceFileError ("FILE: cannot WHAT: why") when the file cannot be written; the old one
// is then intact and no temporary file is left.
void replace_file(const std::filesystem::path& file, const std::string& text);

}  // namespace nurbsd::interp
