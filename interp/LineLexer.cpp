#include "interp/LineLexer.hpp"

#include <fmt/format.h>

#include <cmath>

#include "interp/ProgramError.hpp"

namespace nurbsd::interp {

namespace {

bool is_letter(char c) { return c >= 'A' && c <= 'Z'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

struct KeywordName {
  std::string_view name;
  OwordKeyword keyword;
};
constexpr KeywordName keywords[] = {
    {"SUB", OwordKeyword::sub},         {"ENDSUB", OwordKeyword::endsub},
    {"CALL", OwordKeyword::call},       {"RETURN", OwordKeyword::return_from},
    {"DO", OwordKeyword::do_loop},           {"WHILE", OwordKeyword::while_loop},
    {"ENDWHILE", OwordKeyword::endwhile}, {"BREAK", OwordKeyword::break_loop},
    {"CONTINUE", OwordKeyword::continue_loop}, {"IF", OwordKeyword::if_branch},
    {"ELSEIF", OwordKeyword::elseif_branch},   {"ELSE", OwordKeyword::else_branch},
    {"ENDIF", OwordKeyword::endif},     {"REPEAT", OwordKeyword::repeat},
    {"ENDREPEAT", OwordKeyword::endrepeat},
};

}  // namespace

const char* to_string(OwordKeyword keyword) {
  for (const KeywordName& k : keywords)
    if (k.keyword == keyword) return k.name.data();
  return "(program number)";
}

void LineLexer::fail(std::size_t at, const std::string& message) const {
  int column = at < columns_.size() ? columns_[at] : (columns_.empty() ? 1 : columns_.back() + 1);
  fail_at_column(column, message);
}

void LineLexer::fail_at_column(int column, const std::string& message) const {
  SourceLocation here = *where_;
  here.column = column;
  throw ProgramError(std::move(here), message);
}

void LineLexer::compact(std::string_view line, LexedLine* comments_out) {
  text_.clear();
  columns_.clear();
  for (std::size_t i = 0; i < line.size(); ++i) {
    char c = line[i];
    if (c == ';') break;
    if (c == '(') {
      std::size_t close = i + 1;
      while (close < line.size() && line[close] != ')') {
        if (line[close] == '(')
          fail_at_column(static_cast<int>(close + 1),
                         "'(' inside a comment: comments do not nest, expected ')' first");
        ++close;
      }
      if (close == line.size())
        fail_at_column(static_cast<int>(i + 1), "comment is not closed: expected ')' on this line");
      if (comments_out)
        comments_out->comments.push_back({std::string(line.substr(i + 1, close - i - 1)), static_cast<int>(i + 1)});
      i = close;
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\r') continue;
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
    text_.push_back(c);
    columns_.push_back(static_cast<int>(i + 1));
  }
}

// Past a parameter reference or a bracketed expression without evaluating it.
void LineLexer::skip_value() {
  int depth = 0;
  while (pos_ < text_.size()) {
    char c = text_[pos_];
    if (c == '[') ++depth;
    else if (c == ']') --depth;
    else if (c == '<') {
      std::size_t close = text_.find('>', pos_);
      pos_ = close == std::string::npos ? text_.size() : close;
    } else if (depth == 0 && c != '#' && !is_digit(c) && c != '.') {
      return;
    }
    ++pos_;
    if (depth == 0 && c == ']') return;
  }
}

bool LineLexer::scan_m99() const {
  for (std::size_t i = 0; i + 2 < text_.size(); ++i) {
    if (text_[i] != 'M' || (i > 0 && is_letter(text_[i - 1]) && text_[i - 1] != 'E')) continue;
    std::size_t j = i + 1;
    while (j < text_.size() && text_[j] == '0') ++j;
    if (j + 1 < text_.size() && text_[j] == '9' && text_[j + 1] == '9' &&
        (j + 2 == text_.size() || !(is_digit(text_[j + 2]) || text_[j + 2] == '.')))
      return true;
  }
  return false;
}

void LineLexer::lex(std::string_view line, const SourceLocation& where, const ParameterTable& parameters,
                    bool block_delete, LexedLine& out, Mode mode) {
  out.clear();
  where_ = &where;
  parameters_ = &parameters;
  saw_m99_ = false;
  const bool evaluate = mode == Mode::Execute;
  compact(line, evaluate ? &out : nullptr);
  pos_ = 0;
  if (!text_.empty() && text_[0] == '/') {
    if (block_delete) {
      out.block_deleted = true;
      return;
    }
    pos_ = 1;
  }
  if (text_ == "%") {
    out.percent = true;
    return;
  }
  // A line number may stand before an O-word: N10 O100 WHILE ...
  std::size_t after_number = pos_;
  if (after_number < text_.size() && text_[after_number] == 'N') {
    ++after_number;
    while (after_number < text_.size() && (is_digit(text_[after_number]) || text_[after_number] == '.')) ++after_number;
  }
  if (after_number < text_.size() && text_[after_number] == 'O') {
    pos_ = after_number;
    lex_oword(out, evaluate);
    return;
  }
  if (!evaluate) {
    saw_m99_ = scan_m99();
    return;
  }
  while (pos_ < text_.size()) {
    char c = text_[pos_];
    depth_ = 0;
    if (c == '#') {
      std::size_t start = pos_++;
      ParameterAssignment assignment;
      assignment.column = columns_[start];
      word_start_ = start;
      assignment.target = parameter_ref();
      if (pos_ >= text_.size() || text_[pos_] != '=')
        fail(pos_, "expected '=' after the parameter: a parameter is set with #n=value (or #<name>=value) "
                   "and read only inside a word's value");
      ++pos_;
      assignment.value = real_value();
      out.assignments.push_back(std::move(assignment));
      continue;
    }
    if (!is_letter(c)) {
      if (c == '%') fail(pos_, "'%' must stand alone on its line (program delimiter)");
      fail(pos_, fmt::format("unexpected '{}': expected a word (a letter and a value) or a "
                             "parameter setting #n=value",
                             c));
    }
    if (c == 'O') fail(pos_, "an O-word must be the first word on its line");
    word_start_ = pos_++;
    Word word;
    word.letter = c;
    word.column = columns_[word_start_];
    word.value = real_value();
    if (!std::isfinite(word.value))
      fail(word_start_, fmt::format("the value of {} is not a finite number", c));
    if (c == 'N') {
      if (!out.words.empty() || !out.assignments.empty())
        fail(word_start_, "line number N must be the first word on the line");
      continue;  // line numbers are labels only
    }
    word.text.assign(text_, word_start_, pos_ - word_start_);
    out.words.push_back(std::move(word));
  }
}

void LineLexer::lex_oword(LexedLine& out, bool evaluate) {
  OwordStatement s;
  std::size_t o_at = pos_++;
  s.column = columns_[o_at];
  word_start_ = o_at;
  depth_ = 0;
  if (pos_ < text_.size() && text_[pos_] == '<') {
    std::size_t close = text_.find('>', pos_);
    if (close == std::string::npos) fail(pos_, "expected '>' to close the O-word name");
    if (close == pos_ + 1) fail(pos_, "the O-word name is empty");
    s.label = text_.substr(pos_, close + 1 - pos_);
    pos_ = close + 1;
  } else if (pos_ < text_.size() && is_digit(text_[pos_])) {
    std::size_t start = pos_;
    while (pos_ < text_.size() && is_digit(text_[pos_])) ++pos_;
    // O0100 and O100 are one label (M98 P100 calls either).
    std::size_t first = start;
    while (first + 1 < pos_ && text_[first] == '0') ++first;
    s.label = text_.substr(first, pos_ - first);
  } else if (pos_ < text_.size() && (text_[pos_] == '[' || text_[pos_] == '#')) {
    // A computed label, O[expression] or O#<name>: found only when executing.
    if (!evaluate) {
      s.label = "[]";
      skip_value();
    } else {
      std::size_t at = pos_;
      double v = real_value();
      if (!(v >= 0 && v < 1e9) || v != std::floor(v))
        fail(at, fmt::format("the O-word number {} is not a whole number from 0", v));
      s.label = fmt::format("{}", static_cast<long>(v));
    }
  } else {
    fail(pos_, "O needs a number or a <name>: O100, O<name>, O[expression] or O#parameter");
  }
  std::size_t kw_start = pos_;
  while (pos_ < text_.size() && is_letter(text_[pos_])) ++pos_;
  std::string_view kw = std::string_view(text_).substr(kw_start, pos_ - kw_start);
  if (!kw.empty()) {
    s.keyword_column = columns_[kw_start];
    bool known = false;
    for (const KeywordName& k : keywords)
      if (k.name == kw) {
        s.keyword = k.keyword;
        known = true;
      }
    if (!known)
      fail(kw_start, fmt::format("{} is not an O-word keyword: expected sub endsub call return do while "
                                 "endwhile break continue if elseif else endif repeat endrepeat",
                                 kw));
  } else if (pos_ < text_.size()) {
    fail(pos_, fmt::format("O{} needs a keyword (sub, call, while, if, ...)", s.label));
  }
  if (!evaluate) {
    out.oword = std::move(s);
    return;
  }
  while (pos_ < text_.size() && text_[pos_] == '[') {
    depth_ = 0;
    s.arguments.push_back(bracketed());
  }
  if (pos_ < text_.size())
    fail(pos_, fmt::format("unexpected '{}' after O{} {}: its values are [expressions]", text_[pos_], s.label,
                           to_string(s.keyword)));
  s.evaluated = true;
  out.oword = std::move(s);
}

}  // namespace nurbsd::interp
