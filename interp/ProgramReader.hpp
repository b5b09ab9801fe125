#pragma once
// The program's lines, read one at a time from a stream, with marks to come back to: loops and
// subroutine calls seek back in the stream instead of keeping lines, so memory does not grow with
// the lines executed. A stream that cannot seek (a pipe) reads straight through; going back on
// one is refused.

#include <cstdint>
#include <istream>
#include <string>

namespace nurbsd::interp {

struct ProgramMark {
  std::int64_t offset = 0;  // bytes from the start of the stream
  int line = 0;             // the line number read last before the mark
  int file = 0;             // which file (ProgramFiles): 0 the program, then its subroutine files
};

class ProgramReader {
 public:
  explicit ProgramReader(std::istream& in);

  // The next line without its newline; false at the end.
  bool next(std::string& line);
  int line() const { return mark_.line; }
  ProgramMark mark() const { return mark_; }  // the position after the line read last
  ProgramMark line_start() const { return line_start_; }  // ... and before it
  bool can_seek() const { return start_ >= 0; }
  void seek(const ProgramMark& mark);         // only where can_seek()

 private:
  std::istream& in_;
  std::int64_t start_;
  ProgramMark mark_;
  ProgramMark line_start_;
};

}  // namespace nurbsd::interp
