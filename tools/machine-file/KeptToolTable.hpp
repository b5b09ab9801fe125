#pragma once
// The tool table a machine keeps from job to job in its tool table file
// ([interpreter].tool_table_file, LinuxCNC's tool.tbl): read once when the machine file is loaded,
// replaced (interp::write_tool_table_file: whole or old, never half) after every job whose G10
// L1/L10/L11 changed a tool. While the file does not exist the machine file's [[tools]] are the
// table; once it does, it is. Every program's interpreter starts from it
// (ProgramTrajectory::interpreter_at). Shared between the daemon thread that replaces it and the
// threads that plan, hence the lock.
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

#include "interp/ToolTableFile.hpp"

namespace nurbsd::machine {

class KeptToolTable {
 public:
  // Reads `file`; absent: `start` (the machine file's [[tools]]). A damaged file is not an
  // exception here: error() says file:line, and whoever runs jobs refuses them.
  KeptToolTable(std::filesystem::path file, interp::ToolTable start);

  const std::filesystem::path& file() const { return file_; }
  bool read_from_file() const { return read_from_file_; }  // the file existed when the machine was loaded
  std::string error() const;
  interp::ToolTable tools() const;
  // Writes `tools` to the file (with the pockets and comments it had), then keeps them. Throws
  // interp::ToolTableFileError (the old file and table stand); refused while error() is set.
  void replace(const interp::ToolTable& tools);

 private:
  std::filesystem::path file_;
  bool read_from_file_ = false;
  mutable std::mutex mutex_;
  interp::ToolTableFile table_;
  std::string error_;
};

// The tools `after` holds otherwise than `before`, one line each for the operator:
// "tool 1: Z30 D6 (was Z50 D6)", "tool 7: Z12 D3 (new)".
std::vector<std::string> tool_changes(const interp::ToolTable& before, const interp::ToolTable& after);

}  // namespace nurbsd::machine
