#include "interp/krl/KrlInterpreter.hpp"

#include <fmt/format.h>

#include <cmath>
#include <memory>
#include <set>

#include "interp/krl/KrlMotionSyntax.hpp"
#include "interp/krl/KrlValue.hpp"

namespace nurbsd::interp::krl {

namespace {

using Type = KrlValue::Type;
using Kind = KrlToken::Kind;

const std::set<std::string>& control_flow() {
  static const std::set<std::string> words = {
      "IF", "THEN", "ELSE", "ENDIF", "FOR", "TO", "ENDFOR", "WHILE", "ENDWHILE", "LOOP", "ENDLOOP", "REPEAT",
      "UNTIL", "SWITCH", "CASE", "DEFAULT", "ENDSWITCH", "GOTO", "EXIT", "CONTINUE", "RETURN", "HALT",
      "INTERRUPT", "TRIGGER", "BRAKE", "RESUME", "WAIT"};
  return words;
}

std::optional<planner::OrientationMode> orientation_of(const std::string& e) {
  using M = planner::OrientationMode;
  if (e == "CONSTANT" || e == "FIXED_ORIENT") return M::fixed_orient;
  if (e == "VAR" || e == "FULL_POSE") return M::full_pose;
  if (e == "Z_POSE") return M::z_pose;
  if (e == "Z_POSE_NO_SPIN") return M::z_pose_no_spin;
  if (e == "X_TANGENT_POSE") return M::x_tangent_pose;
  return std::nullopt;
}

}  // namespace

KrlInterpreter::KrlInterpreter(std::istream& program, std::string file_name) : in_(program) {
  at_.file = std::make_shared<const std::string>(std::move(file_name));
}

std::optional<RobotBlock> KrlInterpreter::next_block() {
  if (failure_) throw *failure_;
  try {
    while (!pending_ && state_ != State::finished) {
      if (!read_statement()) {
        if (state_ == State::before_def) fail(1, "the program is empty: it must be DEF name() ... END");
        if (spline_) throw ProgramError(spline_->at(), "SPLINE without ENDSPLINE");
        if (nurbs_) throw ProgramError(nurbs_->at(), "NURBS without ENDNURBS");
        fail(1, fmt::format("missing END of DEF {}()", program_name_));
      }
      execute();
    }
  } catch (const ProgramError& e) {
    failure_ = e;
    throw;
  }
  std::optional<RobotBlock> out = std::move(pending_);
  pending_.reset();
  return out;
}

void KrlInterpreter::lex_line() {
  int bad = 0;
  std::vector<KrlToken> tokens = lex_krl_line(line_, bad);
  if (bad) fail(bad, fmt::format("unexpected character '{}'", line_[bad - 1]));
  statement_ = KrlTokenCursor(std::move(tokens), at_);
}

bool KrlInterpreter::read_statement() {
  while (std::getline(in_, line_)) {
    ++at_.line;
    const std::size_t first = line_.find_first_not_of(" \t\r");
    if (first != std::string::npos && line_[first] == '&') {
      if (state_ != State::before_def) fail(static_cast<int>(first) + 1, "& header lines must come before DEF");
      continue;  // &ACCESS, &REL, &PARAM: editor metadata
    }
    lex_line();
    if (!statement_.tokens().empty()) return true;
  }
  return false;
}

void KrlInterpreter::fail(int column, const std::string& message) const { KrlTokenCursor({}, at_).fail(column, message); }

void KrlInterpreter::emit(RobotPayload payload, const SourceLocation& at, bool approximated) {
  RobotBlock b{std::move(payload), at, modal_};
  b.modal.approximated = approximated;
  pending_ = std::move(b);
}

void KrlInterpreter::execute() {
  KrlTokenCursor& c = statement_;
  const KrlToken& head = c.head();
  switch (state_) {
    case State::before_def: execute_def(); return;
    case State::body: execute_body(); return;
    case State::spline:
      if (head.kind == Kind::name && head.text.front() == '$') return assign_system();
      if (spline_->read(c, values_, modal_, targets_)) {
        state_ = State::body;
        emit(std::move(spline_->move()), spline_->at(), spline_->approximated());
        spline_.reset();
      }
      return;
    case State::nurbs:
      if (nurbs_->read(c, values_, modal_, targets_)) {
        state_ = State::body;
        emit(std::move(nurbs_->move()), nurbs_->at(), nurbs_->approximated());
        nurbs_.reset();
      }
      return;
    case State::finished: return;
  }
}

void KrlInterpreter::execute_def() {
  KrlTokenCursor& c = statement_;
  const KrlToken& head = c.head();
  if (head.kind != Kind::name || head.text != "DEF")
    c.fail(head, fmt::format("the program must begin with DEF name(), found '{}'", head.text));
  c.skip();
  const KrlToken& name = c.take("the program name");
  if (name.kind != Kind::name) c.fail(name, "expected the program name after DEF");
  program_name_ = name.text;
  c.expect_punct('(', "'(' after the program name");
  if (const KrlToken* t = c.peek(); t && !(t->kind == Kind::punct && t->text == ")"))
    c.fail(*t, "program parameters are not supported: DEF name()");
  c.expect_punct(')', "')'");
  c.expect_end("DEF name()");
  state_ = State::body;
}

void KrlInterpreter::execute_body() {
  KrlTokenCursor& c = statement_;
  const KrlToken& head = c.head();
  if (head.kind == Kind::name && head.text.front() == '$') return assign_system();
  if (head.kind != Kind::name) c.fail(head, fmt::format("expected a statement, found '{}'", head.text));
  const std::string& w = head.text;
  if (w == "END") {
    c.skip();
    c.expect_end("END");
    check_rest_after_end();
    state_ = State::finished;
    return;
  }
  if (w == "DECL") return values_.declare(c);
  if (w == "PTP") return motion_ptp();
  if (w == "LIN") return motion_lin();
  if (w == "CIRC") return motion_circ();
  if (w == "WAIT") return wait();
  if (w == "SPLINE") {
    spline_ = KrlSplineBlock::open(c);
    state_ = State::spline;
    return;
  }
  if (w == "NURBS") {
    nurbs_ = KrlNurbsBlock::open(c);
    state_ = State::nurbs;
    return;
  }
  if (w == "SPL" || w == "SLIN" || w == "SCIRC") c.fail(head, fmt::format("{} outside SPLINE ... ENDSPLINE", w));
  if (w == "ENDSPLINE") c.fail(head, "ENDSPLINE without SPLINE");
  if (w == "NCP" || w == "KNOTS" || w == "ENDNURBS") c.fail(head, fmt::format("{} outside NURBS ... ENDNURBS", w));
  if (w == "DEF" || w == "DEFFCT" || w == "DEFDAT" || w == "GLOBAL") c.fail(head, "nested DEF is not supported");
  if (type_of(w)) c.fail(head, fmt::format("declare {} variables with DECL {} name", w, w));
  if (control_flow().count(w)) c.fail(head, fmt::format("{} is not supported: KRL control flow is outside the subset", w));
  const std::vector<KrlToken>& tokens = c.tokens();
  if (tokens.size() > 1 && tokens[1].kind == Kind::punct && tokens[1].text == "(")
    c.fail(head, fmt::format("calls ({}(...)) are not supported", w));
  if (tokens.size() > 1 && tokens[1].kind == Kind::punct && tokens[1].text == "=") return values_.assign(c);
  if (values_.has_variable(w.substr(0, w.find('.')))) return values_.assign(c);
  c.fail(head, fmt::format("unknown statement '{}'", w));
}

void KrlInterpreter::check_rest_after_end() {
  while (std::getline(in_, line_)) {
    ++at_.line;
    lex_line();
    if (statement_.tokens().empty()) continue;
    const KrlToken& head = statement_.head();
    if (head.kind == Kind::name && head.text == "DEF")
      statement_.fail(head, "local subroutines (a second DEF) are not supported");
    statement_.fail(head, "statement after END");
  }
}

void KrlInterpreter::assign_system() {
  KrlTokenCursor& c = statement_;
  const KrlToken& var = c.take("a system variable");
  std::string name = var.text;
  int index = 0;
  if (name == "$VEL_AXIS" || name == "$ACC_AXIS") {
    c.expect_punct('[', "'[' and the axis number");
    const KrlToken& at = c.upcoming();
    const double i = c.number("the axis number");
    if (i != std::floor(i) || i < 1 || i > 6) c.fail(at, fmt::format("{} index must be 1..6", name));
    index = static_cast<int>(i);
    c.expect_punct(']', "']'");
  } else if (const KrlToken* t = c.peek(); t && t->kind == Kind::punct && t->text == "[") {
    c.fail(var, fmt::format("system variable {} is not supported", name));
  }
  c.expect_punct('=', "'='");
  const auto positive = [&](const char* what) {
    const KrlToken& at = c.upcoming();
    const double x = c.number(what);
    if (!(x > 0) || !std::isfinite(x)) c.fail(at, fmt::format("{} must be > 0", name));
    return x;
  };
  if (name == "$VEL.CP") {
    modal_.vel_cp_mm_s = positive("a speed in m/s") * 1000.0;
  } else if (name == "$ACC.CP") {
    modal_.acc_cp_mm_s2 = positive("an acceleration in m/s^2") * 1000.0;
  } else if (name == "$VEL.ORI1") {
    modal_.vel_ori1_deg_s = positive("a speed in deg/s");
  } else if (name == "$VEL.ORI2") {
    modal_.vel_ori2_deg_s = positive("a speed in deg/s");
  } else if (name == "$VEL_AXIS" || name == "$ACC_AXIS") {
    const KrlToken& at = c.upcoming();
    const double pct = c.number("a percentage");
    if (!(pct > 0) || pct > 100) c.fail(at, fmt::format("{}[{}] must be in (0, 100] percent", name, index));
    (name == "$VEL_AXIS" ? modal_.vel_axis_pct : modal_.acc_axis_pct)[index - 1] = pct;
  } else if (name == "$APO.CDIS") {
    const KrlToken& at = c.upcoming();
    const double d = c.number("a distance in mm");
    if (!(d >= 0) || !std::isfinite(d)) c.fail(at, "$APO.CDIS must be >= 0 mm");
    modal_.apo_cdis_mm = d;
  } else if (name == "$TOOL" || name == "$BASE") {
    const KrlToken& at = c.upcoming();
    const KrlValue v = values_.read(c, Type::frame, "a FRAME");
    for (int i = 0; i < 6; ++i)
      if (!v.values[i]) c.fail(at, fmt::format("{} needs all of X Y Z A B C", name));
    (name == "$TOOL" ? modal_.tool : modal_.base) = frame_of(v);
  } else if (name == "$ORI_TYPE" || name == "$CIRC_TYPE") {
    const KrlToken& e = c.take("an #enum value");
    if (e.kind != Kind::enum_literal) c.fail(e, fmt::format("expected an #enum value for {}", name));
    if (name == "$ORI_TYPE") {
      const auto mode = orientation_of(e.text);
      if (!mode)
        c.fail(e, fmt::format("$ORI_TYPE #{} is not supported: #CONSTANT, #VAR, #FIXED_ORIENT, #Z_POSE, "
                              "#Z_POSE_NO_SPIN, #FULL_POSE or #X_TANGENT_POSE",
                              e.text));
      modal_.orientation = *mode;
    } else {
      if (e.text != "BASE" && e.text != "PATH")
        c.fail(e, fmt::format("$CIRC_TYPE #{} is not #BASE or #PATH", e.text));
      modal_.circ_type = e.text == "BASE" ? CircType::base : CircType::path;
    }
  } else {
    c.fail(var, fmt::format("system variable {} is not supported", name));
  }
  c.expect_end("the assignment");
}

// ---- motions ----

void KrlInterpreter::motion_ptp() {
  KrlTokenCursor& c = statement_;
  const KrlToken& head = c.take("PTP");
  const KrlToken& at = c.upcoming();
  KrlValue v = values_.read(c, std::nullopt, "a target");
  targets_.complete(c, v, at);
  PtpMove move;
  if (is_axis(v.type)) {
    JointTarget j;
    for (int i = 0; i < 6; ++i) j.deg[i] = *v.values[i];
    targets_.set_axes(j.deg);
    move.target = j;
  } else {
    targets_.set_cartesian(v);
    move.target = RobotPose{frame_of(v), v.status, v.turn};
  }
  const bool approx = take_approximation(c);
  c.expect_end("the PTP target");
  emit(move, c.location(head), approx);
}

void KrlInterpreter::motion_lin() {
  KrlTokenCursor& c = statement_;
  const KrlToken& head = c.take("LIN");
  require_path_settings(c, head, "LIN", false, modal_, targets_);
  LinMove move{targets_.read_cartesian(c, values_, "a Cartesian target")};
  const bool approx = take_approximation(c);
  c.expect_end("the LIN target");
  emit(move, c.location(head), approx);
}

void KrlInterpreter::motion_circ() {
  KrlTokenCursor& c = statement_;
  const KrlToken& head = c.take("CIRC");
  require_path_settings(c, head, "CIRC", true, modal_, targets_);
  CircMove move;
  // Both points take what they leave out from the start, not the target from the auxiliary point.
  move.aux = targets_.read_auxiliary(c, values_, "the auxiliary point");
  c.expect_punct(',', "',' and the target");
  move.target = targets_.read_cartesian(c, values_, "the target");
  move.angle_deg = take_circular_angle(c);
  const bool approx = take_approximation(c);
  c.expect_end("the CIRC target");
  emit(move, c.location(head), approx);
}

void KrlInterpreter::wait() {
  KrlTokenCursor& c = statement_;
  const KrlToken& head = c.take("WAIT");
  const KrlToken& sec = c.take("SEC");
  if (sec.kind != Kind::name || sec.text != "SEC")
    c.fail(sec, "WAIT FOR (conditions) is not supported: only WAIT SEC t");
  const KrlToken& at = c.upcoming();
  const double t = c.number("the time in s");
  if (!(t >= 0) || !std::isfinite(t)) c.fail(at, "WAIT SEC needs a time >= 0 s");
  c.expect_end("WAIT SEC t");
  emit(WaitTime{t}, c.location(head), false);
}

}  // namespace nurbsd::interp::krl
