#pragma once
// The INI setting of LinuxCNC's test cases that nurbsd's interpreter takes: [RS274NGC]
// SUBROUTINE_PATH, directories separated by `:`, relative to where rs274 runs (the case's folder);
// like LinuxCNC, a directory that does not exist is dropped. Every other setting is listed, for the
// test to refuse the case rather than run it without.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "interp/SubroutinePath.hpp"

namespace nurbsd::interp::test {

struct LinuxCncIni {
  SubroutinePath subroutine_path;
  std::vector<std::string> other_settings;  // "SECTION.KEY"
};

inline std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

inline LinuxCncIni read_linuxcnc_ini(const std::filesystem::path& ini, const std::filesystem::path& run_dir) {
  LinuxCncIni out;
  std::vector<std::filesystem::path> dirs;
  std::ifstream in(ini);
  std::string section;
  for (std::string line; std::getline(in, line);) {
    line = trimmed(line);
    if (line.empty() || line[0] == '#' || line[0] == ';') continue;
    if (line[0] == '[') {
      section = line.substr(1, line.find(']') - 1);
      continue;
    }
    const auto eq = line.find('=');
    const std::string key = trimmed(line.substr(0, eq));
    if (section != "RS274NGC" || key != "SUBROUTINE_PATH" || eq == std::string::npos) {
      out.other_settings.push_back(section + "." + key);
      continue;
    }
    std::istringstream entries(trimmed(line.substr(eq + 1)));
    for (std::string entry; std::getline(entries, entry, ':');) {
      const std::filesystem::path dir = run_dir / trimmed(entry);
      if (std::filesystem::is_directory(dir)) dirs.push_back(std::filesystem::canonical(dir));
    }
  }
  out.subroutine_path = SubroutinePath(std::move(dirs));
  return out;
}

}  // namespace nurbsd::interp::test
