#pragma once
// A tool table file in LinuxCNC's format (its `tool.tbl`, [EMCIO] TOOL_TABLE): one tool a line,
// `T1 P1 X0 Y0 Z25.0 D6.0 ;comment`, words in any order, lengths in the machine's unit; a line
// starting with `;` is a comment. The daemon keeps the table in it from job to job (G10 L1, L10,
// L11), written whole or not at all (replace_file). nurbsd's machines have X Y Z: LinuxCNC's A B C U V
// W offsets and lathe words I J Q are read only as 0, so that rewriting the file loses nothing.

#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>

#include "interp/ToolTable.hpp"

namespace nurbsd::interp {

class ToolTableFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What the file says of a tool besides its offsets, kept when the table is written back.
struct ToolTableNote {
  int pocket = 0;       // LinuxCNC's P (nurbsd changes no tools by pocket); 0: none, written as the tool number
  std::string comment;  // after `;`
};

struct ToolTableFile {
  ToolTable tools;
  std::map<int, ToolTableNote> notes;  // by tool number
};

// An absent file: nullopt. Throws ToolTableFileError naming file:line. mm_per_unit: the file's
// length unit (1 for nurbsd's machines; 25.4 for LinuxCNC's standalone rs274, which works in inches).
std::optional<ToolTableFile> read_tool_table_file(const std::filesystem::path& file, double mm_per_unit = 1.0);

// One tool as the file writes it, without T and P: "Z30 D6" (X and Y only when not 0), in mm.
std::string tool_words(const Tool& tool);

// Throws ToolTableFileError when the file cannot be written; the old one is then intact.
void write_tool_table_file(const std::filesystem::path& file, const ToolTableFile& table);

}  // namespace nurbsd::interp
