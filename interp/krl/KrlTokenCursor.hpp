#pragma once
// One KRL statement's tokens, read left to right; every error names the statement's file, line and column.

#include <cstddef>
#include <utility>
#include <string>
#include <vector>

#include "interp/ProgramError.hpp"
#include "interp/krl/KrlLexer.hpp"

namespace nurbsd::interp::krl {

class KrlTokenCursor {
 public:
  KrlTokenCursor() = default;
  // line: the statement's file and line; its column is ignored.
  KrlTokenCursor(std::vector<KrlToken> tokens, SourceLocation line);

  const std::vector<KrlToken>& tokens() const { return tokens_; }
  const KrlToken& head() const { return tokens_[0]; }
  const KrlToken* peek(std::size_t ahead = 0) const;  // nullptr past the end of the line
  const KrlToken& upcoming();    // the next token, or an empty one at the end of the line
  void skip() { ++pos_; }
  void rewind() { pos_ = 0; }

  const KrlToken& take(const char* expected);
  bool take_punct(char c);
  void expect_punct(char c, const char* what);
  void expect_end(const char* after) const;
  double number(const char* what);  // a literal, optionally signed: KRL expressions are outside the subset

  SourceLocation location(const KrlToken& t) const { return location(t.column); }
  SourceLocation location(int column) const;
  [[noreturn]] void fail(const KrlToken& t, const std::string& message) const { fail(t.column, message); }
  [[noreturn]] void fail(int column, const std::string& message) const;

 private:
  int end_column() const;

  std::vector<KrlToken> tokens_;
  std::size_t pos_ = 0;
  KrlToken end_token_;
  SourceLocation line_;
};

}  // namespace nurbsd::interp::krl
