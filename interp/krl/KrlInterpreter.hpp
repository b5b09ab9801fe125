#pragma once
// The KUKA KRL subset nurbsd runs (README "KRL programs" lists every statement), pulled motion by
// motion from a stream like GcodeInterpreter: next_block() reads only the lines it needs. Anything
// outside the subset is a ProgramError (file:line:col), never skipped; after one, every call rethrows it.

#include <array>
#include <istream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "interp/ProgramError.hpp"
#include "interp/krl/KrlLexer.hpp"
#include "interp/krl/RobotBlock.hpp"

namespace nurbsd::interp::krl {

// A DECL'd variable or an aggregate literal: the components given so far.
struct KrlValue {
  enum class Type { pos, e6pos, frame, axis, e6axis };
  Type type = Type::pos;
  std::array<std::optional<double>, 6> values;  // X Y Z A B C, or A1..A6
  std::optional<int> status, turn;
};

class KrlInterpreter {
 public:
  KrlInterpreter(std::istream& program, std::string file_name);

  // The next motion or wait in program order; empty after END.
  std::optional<RobotBlock> next_block();

  int lines_read() const { return at_.line; }

 private:
  enum class State { before_def, body, spline, nurbs, finished };

  bool read_statement();  // false at the end of the stream
  void execute();
  void execute_body();
  void execute_spline_point();
  void execute_nurbs_line();
  void finish_spline();
  void finish_nurbs();
  void check_rest_after_end();

  void declare();
  void assign_variable();
  void assign_system();
  void motion_ptp();
  void motion_lin();
  void motion_circ();
  void wait();

  // Parsing the current statement's tokens from pos_.
  const KrlToken* peek() const;
  const KrlToken& upcoming();  // the next token, or an empty one at the end of the line
  int end_column() const;
  std::optional<double> optional_circular_angle();  // `, CA angle`
  void require_path_settings(const KrlToken& head, const char* motion, bool needs_position) const;
  const KrlToken& take(const char* expected);
  bool take_punct(char c);
  void expect_punct(char c, const char* what);
  void expect_end(const char* after);
  double number(const char* what);
  KrlValue value(std::optional<KrlValue::Type> expected, const char* what);
  KrlValue aggregate(std::optional<KrlValue::Type> expected);
  bool take_approximation();
  void fill_from_current(KrlValue& v, const KrlToken& at);
  RobotPose cartesian_target(const char* what);

  SourceLocation location(const KrlToken& t) const;
  SourceLocation location(int column) const;
  [[noreturn]] void fail(const KrlToken& t, const std::string& message) const;
  [[noreturn]] void fail(int column, const std::string& message) const;
  void emit(RobotPayload payload, const KrlToken& at, bool approximated);
  void emit(RobotPayload payload, const SourceLocation& at, bool approximated);

  std::istream& in_;
  SourceLocation at_;
  std::string line_;
  std::vector<KrlToken> tokens_;
  std::size_t pos_ = 0;
  KrlToken end_token_;
  State state_ = State::before_def;
  std::string program_name_;
  std::map<std::string, KrlValue> variables_;
  RobotModal modal_;
  std::optional<KrlValue> cartesian_;  // the last Cartesian target, to fill partial targets
  std::optional<std::array<double, 6>> axes_;  // the last joint target
  // SPLINE / NURBS under construction.
  SplineMove spline_;
  NurbsPoseMove nurbs_;
  SourceLocation block_at_;  // the SPLINE or NURBS line
  bool nurbs_has_knots_ = false;
  std::optional<RobotBlock> pending_;
  std::optional<ProgramError> failure_;
};

}  // namespace nurbsd::interp::krl
