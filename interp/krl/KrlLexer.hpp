#pragma once
// One KRL line as tokens: names (with $ and . inside, upper-cased: KRL ignores case), numbers
// (including KUKA's 'B0110' binary and 'H1F' hex literals), #enum values and punctuation. A `;`
// starts a comment to the end of the line.

#include <string>
#include <string_view>
#include <vector>

namespace nurbsd::interp::krl {

struct KrlToken {
  enum class Kind { name, number, enum_literal, punct };
  Kind kind = Kind::punct;
  std::string text;  // Name/Enum: upper case; Punct: the character
  double value = 0;  // Number
  int column = 0;    // 1-based byte column in the line
};

// bad_column: 0 when the whole line lexed, else the column of the first character that is no token.
std::vector<KrlToken> lex_krl_line(std::string_view line, int& bad_column);

}  // namespace nurbsd::interp::krl
