#include "interp/krl/KrlLexer.hpp"

#include <cctype>
#include <charconv>
#include <cstdlib>

namespace nurbsd::interp::krl {

namespace {

bool name_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == '$'; }
bool name_char(char c) { return name_start(c) || std::isdigit(static_cast<unsigned char>(c)) || c == '.'; }
bool digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

std::string upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace

std::vector<KrlToken> lex_krl_line(std::string_view line, int& bad_column) {
  std::vector<KrlToken> tokens;
  bad_column = 0;
  std::size_t i = 0;
  while (i < line.size()) {
    const char c = line[i];
    const int column = static_cast<int>(i) + 1;
    if (c == ';') break;
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else if (name_start(c) || (c == '#' && i + 1 < line.size() && name_start(line[i + 1]))) {
      std::size_t j = i + 1;
      while (j < line.size() && name_char(line[j])) ++j;
      tokens.push_back({c == '#' ? KrlToken::Kind::enum_literal : KrlToken::Kind::name,
                        upper(line.substr(c == '#' ? i + 1 : i, j - i - (c == '#' ? 1 : 0))), 0, column});
      i = j;
    } else if (digit(c) || (c == '.' && i + 1 < line.size() && digit(line[i + 1]))) {
      double v = 0;
      const auto [end, ec] = std::from_chars(line.data() + i, line.data() + line.size(), v);
      if (ec != std::errc()) {
        bad_column = column;
        return tokens;
      }
      const std::size_t j = static_cast<std::size_t>(end - line.data());
      tokens.push_back({KrlToken::Kind::number, std::string(line.substr(i, j - i)), v, column});
      i = j;
    } else if (c == '\'') {
      // 'B0110' or 'H1F': KUKA's literals for S and T.
      const std::size_t close = line.find('\'', i + 1);
      if (close == std::string_view::npos || close < i + 3) {
        bad_column = column;
        return tokens;
      }
      const char base = static_cast<char>(std::toupper(static_cast<unsigned char>(line[i + 1])));
      const std::string_view digits = line.substr(i + 2, close - i - 2);
      long v = 0;
      const int radix = base == 'B' ? 2 : base == 'H' ? 16 : 0;
      const auto [end, ec] =
          radix ? std::from_chars(digits.data(), digits.data() + digits.size(), v, radix) : std::from_chars_result{};
      if (radix == 0 || ec != std::errc() || end != digits.data() + digits.size()) {
        bad_column = column;
        return tokens;
      }
      tokens.push_back({KrlToken::Kind::number, std::string(line.substr(i, close + 1 - i)), static_cast<double>(v), column});
      i = close + 1;
    } else if (std::string_view("{}(),=[]:-+").find(c) != std::string_view::npos) {
      tokens.push_back({KrlToken::Kind::punct, std::string(1, c), 0, column});
      ++i;
    } else {
      bad_column = column;
      return tokens;
    }
  }
  return tokens;
}

}  // namespace nurbsd::interp::krl
