#include "interp/krl/KrlTokenCursor.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace nurbsd::interp::krl {

using Kind = KrlToken::Kind;

KrlTokenCursor::KrlTokenCursor(std::vector<KrlToken> tokens, SourceLocation line)
    : tokens_(std::move(tokens)), line_(std::move(line)) {}

SourceLocation KrlTokenCursor::location(int column) const {
  SourceLocation l = line_;
  l.line = std::max(l.line, 1);
  l.column = column;
  return l;
}

void KrlTokenCursor::fail(int column, const std::string& message) const { throw ProgramError(location(column), message); }

const KrlToken* KrlTokenCursor::peek(std::size_t ahead) const {
  return pos_ + ahead < tokens_.size() ? &tokens_[pos_ + ahead] : nullptr;
}

int KrlTokenCursor::end_column() const {
  if (tokens_.empty()) return 1;
  const KrlToken& last = tokens_.back();  // an #enum's text leaves out its '#'
  return last.column + static_cast<int>(last.text.size()) + (last.kind == Kind::enum_literal ? 1 : 0);
}

const KrlToken& KrlTokenCursor::upcoming() {
  if (pos_ < tokens_.size()) return tokens_[pos_];
  end_token_ = {Kind::punct, "", 0, end_column()};
  return end_token_;
}

const KrlToken& KrlTokenCursor::take(const char* expected) {
  if (pos_ >= tokens_.size()) fail(end_column(), fmt::format("expected {} at the end of the line", expected));
  return tokens_[pos_++];
}

bool KrlTokenCursor::take_punct(char c) {
  const KrlToken* t = peek();
  if (t && t->kind == Kind::punct && t->text[0] == c) {
    ++pos_;
    return true;
  }
  return false;
}

void KrlTokenCursor::expect_punct(char c, const char* what) {
  const KrlToken& t = take(what);
  if (t.kind != Kind::punct || t.text[0] != c) fail(t, fmt::format("expected {}, found '{}'", what, t.text));
}

void KrlTokenCursor::expect_end(const char* after) const {
  if (const KrlToken* t = peek()) fail(*t, fmt::format("unexpected '{}' after {}", t->text, after));
}

double KrlTokenCursor::number(const char* what) {
  const KrlToken& first = take(what);
  double sign = 1;
  const KrlToken* t = &first;
  if (first.kind == Kind::punct && (first.text == "-" || first.text == "+")) {
    sign = first.text == "-" ? -1 : 1;
    t = &take(what);
  }
  if (t->kind == Kind::name)
    fail(*t, fmt::format("expected {} as a number: expressions and variables are not supported here", what));
  if (t->kind != Kind::number) fail(*t, fmt::format("expected {}, found '{}'", what, t->text));
  return sign * t->value;
}

}  // namespace nurbsd::interp::krl
