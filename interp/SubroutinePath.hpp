#pragma once
// Where a subroutine the program does not define is looked for: LinuxCNC's [RS274NGC]
// SUBROUTINE_PATH, the machine file's [interpreter].subroutine_path. `O<name> call` (or M98 P<n>)
// of a name not defined before the call opens `<name>.ngc`, the name in lower case as LinuxCNC
// reads every program, in the first of these directories that holds it. Nothing else is searched:
// not the program's own directory, not the working directory, and a name that is no plain file name
// (a `/`, a leading `.`, a `~` or `$` that LinuxCNC would expand) is never looked up.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace nurbsd::interp {

class SubroutinePath {
 public:
  SubroutinePath() = default;
  // Searched in this order; the machine file's loader makes relative entries absolute.
  explicit SubroutinePath(std::vector<std::filesystem::path> directories) : directories_(std::move(directories)) {}

  bool empty() const { return directories_.empty(); }
  const std::vector<std::filesystem::path>& directories() const { return directories_; }

  // The file of a label ("<NAME>" or "100"), if one of the directories holds it; nothing for a
  // label that is no plain file name.
  std::optional<std::filesystem::path> find(std::string_view label) const;
  // The directories for a message: 'subs', '/opt/cam/subs'.
  std::string described() const;

 private:
  std::vector<std::filesystem::path> directories_;
};

// "name.ngc" for the label "<NAME>" (or "100.ngc" for "100"); empty when the label cannot name a
// file in a directory: a character other than a letter, a digit, `_`, `-` or `.`, or a leading `.`.
std::string subroutine_file_name(std::string_view label);

}  // namespace nurbsd::interp
