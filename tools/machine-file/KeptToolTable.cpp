#include "tools/machine-file/KeptToolTable.hpp"

#include <fmt/format.h>

namespace nurbsd::machine {

KeptToolTable::KeptToolTable(std::filesystem::path file, interp::ToolTable start) : file_(std::move(file)) {
  table_.tools = std::move(start);
  try {
    if (std::optional<interp::ToolTableFile> read = interp::read_tool_table_file(file_)) {
      table_ = std::move(*read);
      read_from_file_ = true;
    }
  } catch (const interp::ToolTableFileError& e) {
    error_ = e.what();
  }
}

std::string KeptToolTable::error() const {
  std::lock_guard lock(mutex_);
  return error_;
}

interp::ToolTable KeptToolTable::tools() const {
  std::lock_guard lock(mutex_);
  return table_.tools;
}

void KeptToolTable::replace(const interp::ToolTable& tools) {
  std::lock_guard lock(mutex_);
  if (!error_.empty()) throw interp::ToolTableFileError(error_ + " (not replaced: fix or remove the file)");
  interp::ToolTableFile next{tools, table_.notes};
  interp::write_tool_table_file(file_, next);
  table_ = std::move(next);
}

std::vector<std::string> tool_changes(const interp::ToolTable& before, const interp::ToolTable& after) {
  std::vector<std::string> changes;
  for (const auto& [number, tool] : after.tools()) {
    const std::optional<interp::Tool> old = before.find(number);
    const std::string now = interp::tool_words(tool);
    if (!old) changes.push_back(fmt::format("tool {}: {} (new)", number, now));
    else if (old->offset_mm != tool.offset_mm || old->diameter_mm != tool.diameter_mm)
      changes.push_back(fmt::format("tool {}: {} (was {})", number, now, interp::tool_words(*old)));
  }
  return changes;
}

}  // namespace nurbsd::machine
