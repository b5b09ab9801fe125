#pragma once
// O-word control flow (LinuxCNC): sub/endsub/call/return with arguments and a return value,
// do/while, while/endwhile, break/continue, if/elseif/else/endif, repeat/endrepeat, and Fanuc
// M98/M99 subprograms. It never keeps program text: a loop or a call seeks the ProgramReader back
// to a mark, a subroutine is known by the mark of its body, and code that does not run is skipped
// by reading its lines for O-words only. What it keeps is bounded by the call depth and the number
// of subroutines, never by the lines executed; a total iteration limit and a call depth limit stop
// a program that would not end (an error at the line that hit it).
// A subroutine the program does not define before its call is looked for as a file of its own
// (`<name>.ngc` along the SubroutinePath, LinuxCNC's SUBROUTINE_PATH) and read there, with its own
// line numbers, as if it stood in the program; only the program itself is read on for a later
// definition.

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "interp/LexedLine.hpp"
#include "interp/ParameterTable.hpp"
#include "interp/ProgramFiles.hpp"
#include "interp/SourceLocation.hpp"
#include "interp/SubroutinePath.hpp"

namespace nurbsd::interp {

struct ControlLimits {
  std::size_t max_iterations = 10'000'000;  // loop turns, repeats and M99 repeats, the whole program
  std::size_t max_call_depth = 100;
};

class ControlFlow {
 public:
  ControlFlow(ProgramFiles& files, ParameterTable& parameters, ControlLimits limits, SubroutinePath path = {})
      : files_(files), parameters_(parameters), limits_(limits), path_(std::move(path)) {}

  // Lines are being skipped (a sub definition, a branch not taken, a search for a subroutine):
  // lex them ControlOnly and hand them to skip().
  bool skipping() const { return skip_.has_value(); }
  // Returns true when this line ends the skip and must itself be executed (lexed again).
  bool skip(const LexedLine& line, bool m99, const SourceLocation& at);

  // An O-word statement in the flow of execution (lexed with its values).
  void execute(const OwordStatement& s, const SourceLocation& at);
  // M98 P L: call the Fanuc subprogram O<label> `repeats` times. M99: return from it.
  void call_fanuc(const std::string& label, int repeats, const SourceLocation& at);
  void fanuc_return(const SourceLocation& at);

  // The end of the stream: throws if a definition, a search or a construct is still open.
  void end_of_stream(const SourceLocation& at) const;
  // The end of a subroutine file (at its last line): always an error, the call is still open.
  [[noreturn]] void end_of_file(const SourceLocation& at) const;
  // Whether the line executing now is inside a subroutine call.
  bool in_call() const;

 private:
  enum class FrameKind { call, fanuc_call, while_loop, do_loop, repeat, branch };
  struct Frame {
    FrameKind kind;
    std::string label;
    ProgramMark mark;  // call: where to return; while: before its while line; do, repeat: the body
    SourceLocation at;
    int remaining = 0;  // repeat, fanuc_call: turns left
  };
  struct Definition {
    ProgramMark body;
    SourceLocation at;
    bool fanuc = false;
  };
  enum class SkipKind {
    definition,  // a sub (or Fanuc O-number) body: ends after its endsub (M99)
    to_branch,   // an if/elseif not taken: ends at its elseif, else or endif, which executes
    past,        // break, a branch done: ends after `until`
    to,          // continue: ends at `until`, which executes
    search,      // a subroutine called before its definition: ends at its sub
  };
  struct Skip {
    SkipKind kind;
    std::string label;
    OwordKeyword until = OwordKeyword::endsub;
    bool fanuc = false;
    SourceLocation at;  // the line that started the skip
    // search: the call to make once the definition is found.
    std::vector<double> arguments;
    ProgramMark resume;
    int repeats = 1;
    bool in_file = false;  // search: in the subroutine file opened for the call
  };

  void define(const OwordStatement& s, const SourceLocation& at, bool fanuc);
  void call(const std::string& label, std::vector<double> arguments, const SourceLocation& at, bool fanuc, int repeats);
  void enter(const Definition& d, const std::string& label, std::vector<double> arguments, const SourceLocation& at,
             bool fanuc, int repeats, const ProgramMark& resume);
  // Why a call finds no subroutine file: ", and no x.ngc is in 'subs'".
  std::string no_file(const std::string& label) const;
  const Frame* innermost_call() const;
  void leave_call(const OwordStatement& s, const SourceLocation& at);
  void loop_statement(const OwordStatement& s, const SourceLocation& at);
  void branch_statement(const OwordStatement& s, const SourceLocation& at);
  Frame* innermost_loop(const std::string& label);
  void jump_back(const ProgramMark& mark, const SourceLocation& at);
  double condition(const OwordStatement& s, const SourceLocation& at) const;
  void require_seek(const SourceLocation& at, const char* what) const;

  ProgramFiles& files_;
  ParameterTable& parameters_;
  ControlLimits limits_;
  SubroutinePath path_;
  std::vector<Frame> frames_;
  std::map<std::string, Definition, std::less<>> definitions_;
  std::optional<Skip> skip_;
  std::optional<std::string> arrived_at_branch_;  // a to_branch skip just ended at this label
  std::size_t iterations_ = 0;
};

}  // namespace nurbsd::interp
