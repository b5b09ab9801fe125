#pragma once
// RS274/NGC lexing of one line: case-insensitive, spaces anywhere outside comments, ( ) and ;
// comments, / block delete, N line numbers, % delimiters, numbered and named parameters,
// bracketed expressions (LinuxCNC's operators and functions) wherever a number may stand, and
// O-word statements. Buffers are reused from line to line.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "interp/LexedLine.hpp"
#include "interp/ParameterTable.hpp"
#include "interp/SourceLocation.hpp"

namespace nurbsd::interp {

class LineLexer {
 public:
  enum class Mode {
    Execute,      // evaluate everything
    ControlOnly,  // code being skipped: find an O-word statement (unevaluated) or an M99, nothing else
  };

  // `where` names the file and line (its column is ignored). Throws ProgramError.
  void lex(std::string_view line, const SourceLocation& where, const ParameterTable& parameters,
           bool block_delete, LexedLine& out, Mode mode = Mode::Execute);

  // Whether the last ControlOnly lex saw an M99 (the end of a Fanuc subprogram).
  bool saw_m99() const { return saw_m99_; }

 private:
  void compact(std::string_view line, LexedLine* comments_out);
  void lex_oword(LexedLine& out, bool evaluate);
  bool scan_m99() const;
  void skip_value();
  double real_value();
  double bracketed();
  double expression(int min_precedence);
  double number();
  double function_call();
  double read_parameter();
  ParameterRef parameter_ref();
  [[noreturn]] void fail(std::size_t at, const std::string& message) const;
  [[noreturn]] void fail_at_column(int column, const std::string& message) const;

  std::string text_;          // the line upper-cased, without spaces and comments
  std::vector<int> columns_;  // original column of each character of text_
  std::size_t pos_ = 0;
  int depth_ = 0;
  std::size_t word_start_ = 0;
  bool saw_m99_ = false;
  const ParameterTable* parameters_ = nullptr;
  const SourceLocation* where_ = nullptr;
};

}  // namespace nurbsd::interp
