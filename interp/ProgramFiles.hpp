#pragma once
// The program and the subroutine files it calls, read as one stream of lines: a mark names the
// file it is in, and seeking to a mark in another file goes on reading that file. Each file counts
// its own lines. A subroutine file is opened when it is first called and stays open for the rest of
// the program (a call or a return is a seek, as within one file): what is kept grows with the
// subroutine files called, never with the lines executed.

#include <filesystem>
#include <fstream>
#include <istream>
#include <memory>
#include <string>
#include <vector>

#include "interp/ProgramReader.hpp"

namespace nurbsd::interp {

class ProgramFiles {
 public:
  ProgramFiles(std::istream& program, std::string file_name);

  // The next line of the file being read, without its newline; false at its end.
  bool next(std::string& line) { return reader().next(line); }
  int line() const { return reader().line(); }
  ProgramMark mark() const { return in_file(reader().mark()); }  // after the line read last
  ProgramMark line_start() const { return in_file(reader().line_start()); }
  bool can_seek() const { return reader().can_seek(); }
  void seek(const ProgramMark& mark);

  // Reads `file` from its start (opened now, or where it was left). False if it cannot be opened.
  bool open(const std::filesystem::path& file);

  bool in_program() const { return current_ == 0; }  // not in a subroutine file
  int program_lines() const { return files_.front().reader->line(); }
  // The name errors and blocks carry: the program's as given, a subroutine file's path.
  const std::shared_ptr<const std::string>& file_name() const { return files_[current_].name; }

 private:
  struct File {
    std::shared_ptr<const std::string> name;
    std::unique_ptr<std::ifstream> stream;  // null for the program: its stream is the caller's
    std::unique_ptr<ProgramReader> reader;
  };
  ProgramReader& reader() { return *files_[current_].reader; }
  const ProgramReader& reader() const { return *files_[current_].reader; }
  ProgramMark in_file(ProgramMark m) const {
    m.file = static_cast<int>(current_);
    return m;
  }

  std::vector<File> files_;
  std::size_t current_ = 0;
};

}  // namespace nurbsd::interp
