#include "interp/SubroutinePath.hpp"

#include <cctype>
#include <system_error>

namespace nurbsd::interp {

std::string subroutine_file_name(std::string_view label) {
  if (label.size() >= 2 && label.front() == '<' && label.back() == '>') label = label.substr(1, label.size() - 2);
  if (label.empty() || label.front() == '.') return {};
  std::string name;
  for (char c : label) {
    const auto u = static_cast<unsigned char>(c);
    if (!std::isalnum(u) && c != '_' && c != '-' && c != '.') return {};
    name += static_cast<char>(std::tolower(u));
  }
  return name + ".ngc";
}

std::optional<std::filesystem::path> SubroutinePath::find(std::string_view label) const {
  const std::string name = subroutine_file_name(label);
  if (name.empty()) return std::nullopt;
  for (const std::filesystem::path& dir : directories_) {
    std::error_code error;
    std::filesystem::path file = dir / name;
    if (std::filesystem::is_regular_file(file, error)) return file;
  }
  return std::nullopt;
}

std::string SubroutinePath::described() const {
  std::string out;
  for (const std::filesystem::path& dir : directories_) {
    if (!out.empty()) out.append(", ");
    out.append("'").append(dir.string()).append("'");
  }
  return out;
}

}  // namespace nurbsd::interp
