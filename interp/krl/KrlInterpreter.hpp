#pragma once
// The KUKA KRL subset nurbsd runs (README "KRL programs" lists every statement), pulled motion by
// motion from a stream like GcodeInterpreter: next_block() reads only the lines it needs. Anything
// outside the subset is a ProgramError (file:line:col), never skipped; after one, every call rethrows it.

#include <istream>
#include <optional>
#include <string>

#include "interp/ProgramError.hpp"
#include "interp/krl/KrlNurbsBlock.hpp"
#include "interp/krl/KrlSplineBlock.hpp"
#include "interp/krl/KrlTargets.hpp"
#include "interp/krl/KrlTokenCursor.hpp"
#include "interp/krl/KrlValueReader.hpp"
#include "interp/krl/RobotBlock.hpp"

namespace nurbsd::interp::krl {

class KrlInterpreter {
 public:
  KrlInterpreter(std::istream& program, std::string file_name);

  // The next motion or wait in program order; empty after END.
  std::optional<RobotBlock> next_block();

  int lines_read() const { return at_.line; }

 private:
  enum class State { before_def, body, spline, nurbs, finished };

  bool read_statement();  // false at the end of the stream
  void lex_line();
  void execute();
  void execute_def();
  void execute_body();
  void check_rest_after_end();

  void assign_system();
  void motion_ptp();
  void motion_lin();
  void motion_circ();
  void wait();

  [[noreturn]] void fail(int column, const std::string& message) const;  // on the line last read
  void emit(RobotPayload payload, const SourceLocation& at, bool approximated);

  std::istream& in_;
  SourceLocation at_;
  std::string line_;
  KrlTokenCursor statement_;
  State state_ = State::before_def;
  std::string program_name_;
  KrlValueReader values_;
  RobotModal modal_;
  KrlTargets targets_;
  std::optional<KrlSplineBlock> spline_;
  std::optional<KrlNurbsBlock> nurbs_;
  std::optional<RobotBlock> pending_;
  std::optional<ProgramError> failure_;
};

}  // namespace nurbsd::interp::krl
