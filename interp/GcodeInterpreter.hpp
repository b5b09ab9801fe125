#pragma once
// RS274/NGC with Fanuc G06.2 and the LinuxCNC NURBS dialects, pulled block by block from a
// stream: next_block() reads only as many lines as it needs, so memory does not grow with the
// program. Errors are thrown as ProgramError (file:line:col); after one, every call rethrows it.

#include <Eigen/Core>
#include <initializer_list>
#include <istream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "interp/DecodedBlock.hpp"
#include "interp/InterpreterSettings.hpp"
#include "interp/LexedLine.hpp"
#include "interp/LineLexer.hpp"
#include "interp/ModalState.hpp"
#include "interp/MotionBlock.hpp"
#include "interp/NurbsCurveAssembler.hpp"
#include "interp/ParameterTable.hpp"
#include "interp/ProgramError.hpp"
#include "interp/UniformNurbsAssembler.hpp"

namespace nurbsd::interp {

class GcodeInterpreter {
 public:
  GcodeInterpreter(std::istream& program, std::string file_name, InterpreterSettings settings = {});

  // The next block in program order; empty at the end of the program (M2, M30, a closing %, or
  // the end of the stream).
  std::optional<MotionBlock> next_block();

  const Eigen::Vector3d& position() const { return position_; }  // program coordinates, mm
  const ParameterTable& parameters() const { return parameters_; }
  const InterpreterSettings& settings() const { return settings_; }
  int lines_read() const { return line_at_.line; }

 private:
  bool read_line();
  void execute_line();
  void execute_ordinary();
  void continue_nurbs();
  void continue_uniform_nurbs();
  void execute_motion(const CodeWord& motion_code);
  void execute_arc(bool clockwise, const SourceLocation& at, const char* name);
  void begin_nurbs(const CodeWord& code);
  void begin_uniform_nurbs(const CodeWord& code);
  void set_tool_length(const CodeWord& code);
  void set_output(const CodeWord& code);
  void set_work_offset(const CodeWord& code);
  void check_end_of_program();
  // Inside a curve only its own words may stand: the first other word on the line, or nullptr.
  const Word* foreign_word(std::string_view letters, std::initializer_list<int> g_keys) const;

  Eigen::Vector3d target_from(const Eigen::Vector3d& base, const char* user);
  void require_feed(const SourceLocation& at, const char* name) const;
  int integer_word(const Word& w, int min, int max, const char* what) const;
  void emit(MotionPayload payload, const SourceLocation& at);
  void emit_event(EventKind kind, double value, const Word& word);

  std::istream& in_;
  InterpreterSettings settings_;
  SourceLocation line_at_;
  std::string line_;
  LineLexer lexer_;
  LexedLine lexed_;
  DecodedBlock block_;
  ParameterTable parameters_;
  ModalState modal_;
  Eigen::Vector3d position_;
  NurbsCurveAssembler nurbs_;
  UniformNurbsAssembler uniform_nurbs_;
  MotionModal curve_modal_;  // the modal state at the block that started the curve
  std::vector<MotionBlock> pending_;
  std::size_t next_pending_ = 0;
  bool finished_ = false;
  bool seen_content_ = false;
  std::optional<ProgramError> failure_;
};

}  // namespace nurbsd::interp
