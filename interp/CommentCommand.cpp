#include "interp/CommentCommand.hpp"

#include <fmt/format.h>

#include <cctype>

namespace nurbsd::interp {

namespace {

bool is_space(char c) { return c == ' ' || c == '\t'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

std::string upper_without_spaces(std::string_view s) {
  std::string out;
  for (char c : s)
    if (!is_space(c)) out.push_back(static_cast<char>(std::toupper(static_cast<unsigned char>(c))));
  return out;
}

}  // namespace

CommentCommand read_comment(std::string_view comment) {
  std::size_t comma = comment.find(',');
  if (comma == std::string_view::npos) return {CommentKind::plain, std::string(comment)};
  std::string key = upper_without_spaces(comment.substr(0, comma));
  CommentKind kind = key == "MSG"     ? CommentKind::message
                     : key == "DEBUG" ? CommentKind::debug
                     : key == "PRINT" ? CommentKind::print
                     : key == "ABORT" ? CommentKind::abort_program
                                      : CommentKind::plain;
  if (kind == CommentKind::plain) return {kind, std::string(comment)};
  std::string text;
  for (char c : comment.substr(comma + 1)) {
    if (is_space(c) && !text.empty() && text.back() == ' ') continue;
    text.push_back(is_space(c) ? ' ' : c);
  }
  return {kind, std::move(text)};
}

std::string with_parameter_values(std::string_view text, const ParameterTable& parameters) {
  std::string out;
  std::string format = "{:.6f}";
  for (std::size_t i = 0; i < text.size();) {
    char c = text[i];
    if (c == '%' && i + 1 < text.size()) {
      // %d, %f (4 decimals), %.Nf: the format of the values after it, and the space after it goes.
      std::size_t j = i + 1;
      std::string spec;
      if (text[j] == 'd') {
        spec = "{:.0f}";
        ++j;
      } else if (text[j] == 'f') {
        spec = "{:.4f}";
        ++j;
      } else if (text[j] == '.' && j + 2 < text.size() && is_digit(text[j + 1]) && text[j + 2] == 'f') {
        spec = fmt::format("{{:.{}f}}", text[j + 1] - '0');
        j += 3;
      }
      if (!spec.empty()) {
        format = spec;
        while (j < text.size() && is_space(text[j])) ++j;
        i = j;
        continue;
      }
    }
    if (c == '#' && i + 1 < text.size() && text[i + 1] == '<') {
      std::size_t close = text.find('>', i);
      if (close != std::string_view::npos) {
        auto v = parameters.named(upper_without_spaces(text.substr(i + 2, close - i - 2)));
        out += v ? fmt::format(fmt::runtime(format), *v) : std::string("######");
        i = close + 1;
        continue;
      }
    }
    if (c == '#' && i + 1 < text.size() && is_digit(text[i + 1])) {
      std::size_t j = i + 1;
      int index = 0;
      while (j < text.size() && is_digit(text[j]) && index <= ParameterTable::last) index = index * 10 + (text[j++] - '0');
      out += ParameterTable::valid(index) ? fmt::format(fmt::runtime(format), parameters.get(index)) : "######";
      i = j;
      continue;
    }
    out.push_back(c);
    ++i;
  }
  return out;
}

}  // namespace nurbsd::interp
