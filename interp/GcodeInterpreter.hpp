#pragma once
// RS274/NGC (LinuxCNC's dialect: O-word control flow, named parameters, offsets, canned cycles)
// with Fanuc M98/M99 and G06.2 and the LinuxCNC NURBS dialects, pulled block by block from a
// stream: next_block() reads only as many lines as it needs, and loops and calls seek back in the
// stream, so memory does not grow with the program or with the lines executed. A subroutine the
// program does not define is read from its own file (InterpreterSettings::subroutine_path); its
// blocks and errors name that file and its lines. Errors are thrown as ProgramError
// (file:line:col); after one, every call rethrows it.

#include <Eigen/Core>
#include <array>
#include <initializer_list>
#include <istream>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "interp/ControlFlow.hpp"
#include "interp/CutterCompensation.hpp"
#include "interp/DecodedBlock.hpp"
#include "interp/InterpreterSettings.hpp"
#include "interp/LexedLine.hpp"
#include "interp/LineLexer.hpp"
#include "interp/ModalState.hpp"
#include "interp/MotionBlock.hpp"
#include "interp/NurbsCurveAssembler.hpp"
#include "interp/ParameterTable.hpp"
#include "interp/ProgramError.hpp"
#include "interp/ProgramFiles.hpp"
#include "interp/ToolTable.hpp"
#include "interp/UniformNurbsAssembler.hpp"
#include "interp/WorkCoordinates.hpp"

namespace nurbsd::interp {

class GcodeInterpreter {
 public:
  GcodeInterpreter(std::istream& program, std::string file_name, InterpreterSettings settings = {});

  // The next block in program order; empty at the end of the program (M2, M30, a closing %, or
  // the end of the stream).
  std::optional<MotionBlock> next_block();

  const Eigen::Vector3d& position() const { return position_; }  // program coordinates, mm
  const Eigen::Vector3d& machine_position() const { return machine_; }
  const ParameterTable& parameters() const { return parameters_; }
  const InterpreterSettings& settings() const { return settings_; }
  const ToolTable& tools() const { return tools_; }
  int lines_read() const { return files_.program_lines(); }  // of the program, not its subroutine files

  // The parameters a parameter file keeps from job to job (#5161..#5390: homes, G92, the work
  // coordinate systems), as they stand now.
  std::map<int, double> persistent_parameters() const;

 private:
  bool read_line();
  void execute_line();
  void execute_comments();
  void execute_ordinary();
  void execute_subprogram(const CodeWord& code);
  void check_end_of_program();

  // Motion (GcodeInterpreter.cpp).
  void execute_motion(const CodeWord& motion_code, bool machine_coordinates);
  void execute_arc(bool clockwise, const SourceLocation& at, const char* name);
  void execute_machine_move(bool rapid, const SourceLocation& at);
  Eigen::Vector3d target_from(const Eigen::Vector3d& base, const char* user);
  void move_to(const Eigen::Vector3d& program_target, bool rapid, const SourceLocation& at);
  void move_to_machine(const Eigen::Vector3d& machine_target, bool rapid, const SourceLocation& at);
  void set_machine(const Eigen::Vector3d& machine);
  void set_program_position(const Eigen::Vector3d& program) { set_machine(coords_.to_machine(program)); }
  void offsets_changed();
  void loaded_tool_changed();

  // Offsets and homes (GcodeOffsets.cpp).
  bool execute_non_modal(const CodeWord& code);
  void set_tool_length(const CodeWord& code);
  void set_output(const CodeWord& code);
  void set_work_offset(const CodeWord& code);
  void set_with_g10(const CodeWord& code);
  void set_tool_with_g10(int l, const SourceLocation& at);
  void set_origin_with_g10(int l, const SourceLocation& at);
  void go_home(const CodeWord& code);
  void store_home(const CodeWord& code);
  void set_axis_offset(const CodeWord& code);

  // Cutter radius compensation (GcodeCutterComp.cpp).
  void set_cutter_comp(const CodeWord& code);
  void check_codes_under_comp() const;
  [[noreturn]] void refuse_under_comp(const Word& word, const char* linuxcnc) const;
  void compensated_line(const Eigen::Vector3d& target, bool rapid, const SourceLocation& at);
  // False when compensation leaves the arc as programmed.
  bool compensated_arc(const Eigen::Vector3d& centre, const Eigen::Vector3d& end, int turn, const SourceLocation& at);
  void finish_comp();
  void release_compensated();

  // Canned cycles (GcodeCannedCycles.cpp).
  void execute_cycle(const SourceLocation& at);

  // NURBS blocks (GcodeNurbsBlocks.cpp).
  void continue_nurbs();
  void continue_uniform_nurbs();
  void begin_nurbs(const CodeWord& code);
  void begin_uniform_nurbs(const CodeWord& code);
  void refuse_rotated_curve(const SourceLocation& at, const char* name) const;
  // Inside a curve only its own words may stand: the first other word on the line, or nullptr.
  const Word* foreign_word(std::string_view letters, std::initializer_list<int> g_keys) const;

  void require_feed(const SourceLocation& at, const char* name) const;
  int integer_word(const Word& w, int min, int max, const char* what) const;
  void emit(MotionPayload payload, const SourceLocation& at);
  void emit_event(EventKind kind, double value, const Word& word);

  std::istream& in_;
  InterpreterSettings settings_;
  ProgramFiles files_;
  SourceLocation line_at_;
  std::string line_;
  LineLexer lexer_;
  LexedLine lexed_;
  DecodedBlock block_;
  ParameterTable parameters_;
  ControlFlow flow_;
  WorkCoordinates coords_;
  ToolTable tools_;
  ModalState modal_;
  Eigen::Vector3d machine_ = Eigen::Vector3d::Zero();   // where the tool is: machine coordinates, mm
  Eigen::Vector3d position_ = Eigen::Vector3d::Zero();  // the same in program coordinates
  NurbsCurveAssembler nurbs_;
  UniformNurbsAssembler uniform_nurbs_;
  MotionModal curve_modal_;  // the modal state at the block that started the curve
  // G41/G42 in force (also with a radius of 0, which moves nothing but still refuses what LinuxCNC
  // refuses under compensation); comp_ is on only with a radius.
  std::optional<CompSide> comp_side_;
  int comp_since_line_ = 0;
  CutterCompensation comp_;
  bool straight_after_comp_ = false;  // the move after G40 (with a radius) must be straight
  std::vector<MotionBlock> pending_;
  std::size_t next_pending_ = 0;
  bool finished_ = false;
  bool seen_content_ = false;
  bool executed_ = false;
  // Coordinate systems with an origin from the machine file, the parameter file or G10 L2/L20:
  // selecting another one is refused rather than run at the machine origin.
  std::array<bool, parameter::systems + 1> system_defined_{};  // a line with words, a parameter setting or an O-word has run
  std::optional<ProgramError> failure_;
};

}  // namespace nurbsd::interp
