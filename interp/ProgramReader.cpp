#include "interp/ProgramReader.hpp"

namespace nurbsd::interp {

ProgramReader::ProgramReader(std::istream& in) : in_(in), start_(static_cast<std::int64_t>(in.tellg())) {
  if (start_ < 0) in_.clear();
}

bool ProgramReader::next(std::string& line) {
  if (!std::getline(in_, line)) return false;
  line_start_ = mark_;
  // Counted, not asked of the stream: tellg() costs a system call per line on a file.
  mark_.offset += static_cast<std::int64_t>(line.size()) + (in_.eof() ? 0 : 1);
  ++mark_.line;
  return true;
}

void ProgramReader::seek(const ProgramMark& mark) {
  in_.clear();
  in_.seekg(start_ + mark.offset);
  mark_ = mark;
  line_start_ = mark;
}

}  // namespace nurbsd::interp
