#pragma once
// A LinuxCNC tool table file (`T1 P1 X0 Y0 Z1.5 D0.25 ;comment`, one tool a line) as nurbsd's
// ToolTable, for running LinuxCNC's test cases and rs274 as a peer. Its values are in the
// machine's unit, which for rs274 without an INI file is the inch.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "interp/ToolTable.hpp"

namespace nurbsd::interp::test {

constexpr double rs274_machine_unit_mm = 25.4;

inline ToolTable read_linuxcnc_tool_table(const std::filesystem::path& file) {
  ToolTable table;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (auto semicolon = line.find(';'); semicolon != std::string::npos) line.resize(semicolon);
    std::istringstream words(line);
    std::string w;
    int number = -1;
    Tool tool;
    while (words >> w) {
      char letter = static_cast<char>(std::toupper(static_cast<unsigned char>(w[0])));
      double v = w.size() > 1 ? std::stod(w.substr(1)) : 0.0;
      const double mm = v * rs274_machine_unit_mm;
      if (letter == 'T') number = static_cast<int>(v);
      else if (letter == 'X') tool.offset_mm.x() = mm;
      else if (letter == 'Y') tool.offset_mm.y() = mm;
      else if (letter == 'Z') tool.offset_mm.z() = mm;
      else if (letter == 'D') tool.diameter_mm = mm;
    }
    if (number > 0) table.set(number, tool);
  }
  return table;
}

}  // namespace nurbsd::interp::test
