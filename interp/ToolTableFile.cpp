#include "interp/ToolTableFile.hpp"

#include <fmt/format.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <string_view>
#include <type_traits>

#include "interp/ReplaceFile.hpp"

namespace nurbsd::interp {

namespace {

constexpr std::string_view blanks = " \t\r";

std::string_view trimmed(std::string_view s) {
  const auto first = s.find_first_not_of(blanks);
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(blanks) - first + 1);
}

// A word's number: LinuxCNC writes "+1.000000"; from_chars takes no '+'.
template <class Number>
bool number_of(std::string_view text, Number& value) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size()) return false;
  if constexpr (std::is_floating_point_v<Number>) return std::isfinite(value);
  return true;
}

// Where a line is, for its errors.
struct LineAt {
  const std::filesystem::path& file;
  int line;
  [[noreturn]] void fail(const std::string& what) const {
    throw ToolTableFileError(fmt::format("{}:{}: {}", file.string(), line, what));
  }
};

}  // namespace

std::optional<ToolTableFile> read_tool_table_file(const std::filesystem::path& file, double mm_per_unit) {
  std::ifstream in(file);
  if (!in) {
    if (!std::filesystem::exists(file)) return std::nullopt;
    throw ToolTableFileError(fmt::format("{}: cannot read it", file.string()));
  }
  ToolTableFile table;
  std::map<int, int> line_of;  // tool number -> the line that gave it
  std::string text;
  for (int line = 1; std::getline(in, text); ++line) {
    const LineAt at{file, line};
    std::string_view s(text);
    std::string comment;
    if (const auto semicolon = s.find(';'); semicolon != std::string_view::npos) {
      comment = trimmed(s.substr(semicolon + 1));
      s = s.substr(0, semicolon);
    }
    s = trimmed(s);
    if (s.empty()) continue;
    int number = -1;
    ToolTableNote note{0, comment};
    Tool tool;
    while (!s.empty()) {
      const auto end = std::min(s.find_first_of(blanks), s.size());
      const std::string_view word = s.substr(0, end);
      s = trimmed(s.substr(end));
      const char letter = static_cast<char>(std::toupper(static_cast<unsigned char>(word.front())));
      const std::string_view value = word.substr(1);
      double v = 0.0;
      if (letter == 'T' || letter == 'P' || letter == 'Q') {
        int n = 0;
        if (!number_of(value, n) || n < (letter == 'T' ? 1 : 0))
          at.fail(fmt::format("expected {} and a whole number{} in '{}'", letter, letter == 'T' ? " from 1" : "", word));
        if (letter == 'T') number = n;
        else if (letter == 'P') note.pocket = n;
        else if (n != 0) at.fail(fmt::format("'{}': nurbsd has no lathe tool orientation (Q): only Q0 is read", word));
        continue;
      }
      if (!std::isalpha(static_cast<unsigned char>(letter)) || !number_of(value, v))
        at.fail(fmt::format("expected a word of T P X Y Z D (LinuxCNC's tool table), got '{}'", word));
      if (letter == 'X' || letter == 'Y' || letter == 'Z') tool.offset_mm[letter - 'X'] = v * mm_per_unit;
      else if (letter == 'D') tool.diameter_mm = v * mm_per_unit;
      else if (std::string_view("ABCUVWIJ").find(letter) == std::string_view::npos)
        at.fail(fmt::format("expected a word of T P X Y Z D (LinuxCNC's tool table), got '{}'", word));
      else if (v != 0.0)
        at.fail(fmt::format("'{}': nurbsd's machines have X Y Z only: a tool's A B C U V W offsets and lathe angles "
                            "I J are read only as 0",
                            word));
    }
    if (number < 0) at.fail("expected T, the tool number");
    if (const auto seen = line_of.find(number); seen != line_of.end())
      at.fail(fmt::format("tool {} again: line {} gave it already", number, seen->second));
    line_of[number] = line;
    table.tools.set(number, tool);
    table.notes[number] = std::move(note);
  }
  return table;
}

std::string tool_words(const Tool& tool) {
  std::string words;
  for (int i = 0; i < 2; ++i)
    if (tool.offset_mm[i] != 0.0) words += fmt::format("{}{} ", "XY"[i], tool.offset_mm[i]);
  return words + fmt::format("Z{} D{}", tool.offset_mm.z(), tool.diameter_mm);
}

void write_tool_table_file(const std::filesystem::path& file, const ToolTableFile& table) {
  std::string text;
  for (const auto& [number, tool] : table.tools.tools()) {
    const auto note = table.notes.find(number);
    const int pocket = note != table.notes.end() && note->second.pocket > 0 ? note->second.pocket : number;
    text += fmt::format("T{} P{} {}", number, pocket, tool_words(tool));
    if (note != table.notes.end() && !note->second.comment.empty()) text += " ;" + note->second.comment;
    text += '\n';
  }
  try {
    replace_file(file, text);
  } catch (const ReplaceFileError& e) {
    throw ToolTableFileError(e.what());
  }
}

}  // namespace nurbsd::interp
