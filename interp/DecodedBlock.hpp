#pragma once
// A lexed line sorted for execution: at most one code per modal group, at most one of every other
// letter. Each code that executes takes the words it uses; a word nobody takes is an error, so no
// word is ever ignored silently.

#include <array>
#include <string>

#include "interp/CodeTable.hpp"
#include "interp/LexedLine.hpp"
#include "interp/SourceLocation.hpp"

namespace nurbsd::interp {

struct CodeWord {
  const Word* word = nullptr;
  int key = 0;  // 10 * G number, or the M number
  explicit operator bool() const { return word != nullptr; }
};

class DecodedBlock {
 public:
  // Throws ProgramError on an unknown or refused code, two codes of one group, a repeated word.
  void decode(const LexedLine& line, const SourceLocation& where);

  const CodeWord& code(CodeGroup group) const { return codes_[static_cast<int>(group)]; }
  const CodeWord& second_coolant() const { return second_coolant_; }
  const Word* peek(char letter) const { return words_[index(letter)]; }
  bool has_axis() const { return peek('X') || peek('Y') || peek('Z'); }
  const Word* first_axis() const { return peek('X') ? peek('X') : peek('Y') ? peek('Y') : peek('Z'); }
  // Marks the word as used by `user` ("G2", "G64", ...); two users of one word are an error.
  const Word* take(char letter, const char* user);
  // The first word nobody took, or nullptr.
  const Word* first_untaken() const;
  SourceLocation at(const Word& word) const;
  SourceLocation at_start() const;  // the line's first word
  const Word* first_word() const { return first_; }

 private:
  static int index(char letter) { return letter - 'A'; }

  std::array<const Word*, 26> words_{};
  std::array<const char*, 26> users_{};
  std::array<CodeWord, static_cast<int>(CodeGroup::count)> codes_{};
  CodeWord second_coolant_;
  const Word* first_ = nullptr;
  SourceLocation where_;
};

}  // namespace nurbsd::interp
