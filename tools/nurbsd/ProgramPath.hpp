#pragma once
// Where LOAD may read from: only regular files inside the program directory, named by a path
// relative to it. Absolute paths and `..` are refused outright; symbolic links are followed,
// and the file actually opened (its real path, read back from the open descriptor, so a link
// swapped in between cannot redirect it) must still lie inside the directory's real path.
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace nurbsd::daemon {

// A program as the daemon hands it to the executor: read once, by us, from a checked file.
struct ProgramText {
  std::string name;             // as the client gave it, relative to the program directory
  std::filesystem::path file;   // its real path
  std::string text;
  // Run from a line of a KRL program: the statements before it are interpreted, their motions not
  // run (KrlRunFromLine.hpp); 0: the whole program.
  int krl_first_line = 0;
};

struct ProgramRead {
  ProgramText program;
  std::string error;  // empty when `program` is valid
};

class ProgramPath {
 public:
  static constexpr std::size_t max_program_bytes = std::size_t{64} << 20;

  // Throws std::runtime_error when `directory` is not an existing directory.
  explicit ProgramPath(const std::filesystem::path& directory);

  const std::filesystem::path& directory() const { return directory_; }
  // Opens and reads `relative`, or says why it is refused.
  ProgramRead read(std::string_view relative) const;

 private:
  std::filesystem::path directory_;  // real path
};

}  // namespace nurbsd::daemon
