#pragma once
// One program line after lexing: its words with evaluated values, its parameter settings
// (applied only after the whole line is read, as RS274/NGC says), its comments, and an O-word
// statement if the line is one.

#include <optional>
#include <string>
#include <vector>

namespace nurbsd::interp {

struct Word {
  char letter = 0;   // upper case
  double value = 0;  // after evaluating parameters and expressions
  int column = 0;    // of the letter, 1-based
  std::string text;  // as written, spaces removed, upper case (for messages)
};

// A numbered parameter (#5) or a named one (#<depth>, stored upper case without spaces).
struct ParameterRef {
  int index = 0;     // 0 for a named parameter
  std::string name;  // empty for a numbered parameter
};

struct ParameterAssignment {
  ParameterRef target;
  double value = 0;
  int column = 0;
};

struct Comment {
  std::string text;  // between the parentheses, as written
  int column = 0;    // of the '('
};

enum class OwordKeyword {
  program_number,  // a Fanuc program number line: O1000 alone
  sub, endsub, call, return_from,
  do_loop, while_loop, endwhile, break_loop, continue_loop,
  if_branch, elseif_branch, else_branch, endif,
  repeat, endrepeat,
};

const char* to_string(OwordKeyword keyword);

struct OwordStatement {
  std::string label;  // "100" for O100, "<NAME>" for O<name>
  OwordKeyword keyword = OwordKeyword::program_number;
  std::vector<double> arguments;  // call: every [..]; while, if, elseif, repeat, return, endsub: at most one
  bool evaluated = false;         // false when lexed only to find the statement (skipping code)
  int column = 0;                 // of the O
  int keyword_column = 0;
};

struct LexedLine {
  std::vector<Word> words;
  std::vector<ParameterAssignment> assignments;
  std::vector<Comment> comments;
  std::optional<OwordStatement> oword;
  bool block_deleted = false;  // started with `/` and the block delete switch is on
  bool percent = false;        // a `%` program delimiter line

  void clear() {
    words.clear();
    assignments.clear();
    comments.clear();
    oword.reset();
    block_deleted = false;
    percent = false;
  }
  bool empty() const { return words.empty() && assignments.empty() && !percent && !oword; }
};

}  // namespace nurbsd::interp
