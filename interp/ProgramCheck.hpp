#pragma once
// Validates a whole program without producing motion: the first error, or how many blocks it
// would make. With the machine's settings (InterpreterSettings::machine_codes) its machine codes too. `nurbs-plan --check` and the daemon run this before anything moves.

#include <cstddef>
#include <istream>
#include <optional>
#include <string>

#include "interp/InterpreterSettings.hpp"
#include "interp/ProgramError.hpp"

namespace nurbsd::interp {

struct ProgramCheck {
  std::size_t blocks = 0;  // every block, events included
  std::size_t lines = 0;
  std::optional<ProgramError> error;

  bool ok() const { return !error; }
};

ProgramCheck check_program(std::istream& program, const std::string& file_name,
                           const InterpreterSettings& settings = {});

// The same over any interpreter with next_block() and lines_read() (G-code, KRL); visit(block) may
// throw ProgramError for a block the machine cannot run.
template <class Interpreter, class Visit>
ProgramCheck check_blocks(Interpreter& interpreter, Visit&& visit) {
  ProgramCheck check;
  try {
    while (auto block = interpreter.next_block()) {
      visit(*block);
      ++check.blocks;
    }
  } catch (const ProgramError& e) {
    check.error = e;
  }
  check.lines = static_cast<std::size_t>(interpreter.lines_read());
  return check;
}

template <class Interpreter>
ProgramCheck check_blocks(Interpreter& interpreter) {
  return check_blocks(interpreter, [](const auto&) {});
}

}  // namespace nurbsd::interp
