#include "interp/DecodedBlock.hpp"

#include <fmt/format.h>

#include <cmath>

#include "interp/ProgramError.hpp"

namespace nurbsd::interp {

namespace {

std::string letter_refusal(char letter) {
  switch (letter) {
    case 'A': case 'B': case 'C': case 'U': case 'V': case 'W':
      return fmt::format("axis {} is not supported: this interpreter drives X Y Z", letter);
    default: return fmt::format("{} is not a word of RS274/NGC", letter);
  }
}

}  // namespace

SourceLocation DecodedBlock::at(const Word& word) const {
  SourceLocation here = where_;
  here.column = word.column;
  return here;
}

SourceLocation DecodedBlock::at_start() const {
  SourceLocation here = where_;
  here.column = first_ ? first_->column : 1;
  return here;
}

void DecodedBlock::decode(const LexedLine& line, const SourceLocation& where) {
  words_.fill(nullptr);
  users_.fill(nullptr);
  codes_.fill(CodeWord{});
  second_coolant_ = {};
  where_ = where;
  first_ = line.words.empty() ? nullptr : &line.words.front();
  for (const Word& w : line.words) {
    if (w.letter == 'G' || w.letter == 'M') {
      CodeWord code{&w, 0};
      CodeLookup found;
      if (w.letter == 'G') {
        double tenths = w.value * 10.0;
        bool exists = tenths >= 0 && tenths < 10000 && std::abs(tenths - std::round(tenths)) < 1e-6;
        if (!exists) throw ProgramError(at(w), fmt::format("{} is not a G code", w.text));
        code.key = static_cast<int>(std::lround(tenths));
        found = lookup_g(code.key);
      } else {
        bool exists = w.value >= 0 && w.value < 1000 && w.value == std::floor(w.value);
        if (!exists) throw ProgramError(at(w), fmt::format("{} is not an M code", w.text));
        code.key = static_cast<int>(w.value);
        found = lookup_m(code.key);
      }
      if (!found.group) throw ProgramError(at(w), found.refusal);
      CodeWord& slot = codes_[static_cast<int>(*found.group)];
      if (slot && *found.group == CodeGroup::coolant && !second_coolant_ &&
          ((slot.key == 7 && code.key == 8) || (slot.key == 8 && code.key == 7))) {
        second_coolant_ = code;
        continue;
      }
      if (slot)
        throw ProgramError(at(w), fmt::format("{} and {} are both in the {} group: only one may "
                                              "stand on a line",
                                              slot.word->text, w.text, to_string(*found.group)));
      slot = code;
      continue;
    }
    static constexpr std::string_view accepted = "DFHIJKLPQRSTXYZ";
    if (accepted.find(w.letter) == std::string_view::npos)
      throw ProgramError(at(w), letter_refusal(w.letter));
    const Word*& slot = words_[index(w.letter)];
    if (slot)
      throw ProgramError(at(w), fmt::format("{} appears twice on the line (first as {})", w.letter,
                                            slot->text));
    slot = &w;
  }
}

const Word* DecodedBlock::take(char letter, const char* user) {
  const Word* w = words_[index(letter)];
  if (!w) return nullptr;
  const char*& by = users_[index(letter)];
  if (by && std::string_view(by) != user)
    throw ProgramError(at(*w), fmt::format("{} is wanted by both {} and {}: put them on separate "
                                           "lines",
                                           w->text, by, user));
  by = user;
  return w;
}

const Word* DecodedBlock::first_untaken() const {
  const Word* first = nullptr;
  for (int i = 0; i < 26; ++i)
    if (words_[i] && !users_[i] && (!first || words_[i]->column < first->column)) first = words_[i];
  return first;
}

}  // namespace nurbsd::interp
