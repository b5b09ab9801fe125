#include "interp/krl/KrlInterpreter.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>
#include <stdexcept>

#include "interp/krl/KukaFrame.hpp"
#include "planner/geometry/Nurbs.hpp"

namespace nurbsd::interp::krl {

namespace {

using Type = KrlValue::Type;
using Kind = KrlToken::Kind;

constexpr double same_point_mm = 1e-4;  // NURBS: "the first control point is the current position"
constexpr double max_circular_angle_deg = 3600.0;  // ten turns
constexpr const char* pose_keys[] = {"X", "Y", "Z", "A", "B", "C"};
constexpr const char* axis_keys[] = {"A1", "A2", "A3", "A4", "A5", "A6"};
constexpr const char* external_keys[] = {"E1", "E2", "E3", "E4", "E5", "E6"};

const char* type_name(Type t) {
  switch (t) {
    case Type::pos: return "POS";
    case Type::e6pos: return "E6POS";
    case Type::frame: return "FRAME";
    case Type::axis: return "AXIS";
    case Type::e6axis: return "E6AXIS";
  }
  return "?";
}

std::optional<Type> type_of(const std::string& name) {
  if (name == "POS") return Type::pos;
  if (name == "E6POS") return Type::e6pos;
  if (name == "FRAME") return Type::frame;
  if (name == "AXIS") return Type::axis;
  if (name == "E6AXIS") return Type::e6axis;
  return std::nullopt;
}

bool is_axis(Type t) { return t == Type::axis || t == Type::e6axis; }

// One family can take the other's value: POS <-> E6POS <-> FRAME, AXIS <-> E6AXIS.
bool compatible(Type to, Type from) { return is_axis(to) == is_axis(from); }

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

Eigen::Isometry3d frame_of(const KrlValue& v) {
  return frame_from_xyzabc(*v.values[0], *v.values[1], *v.values[2], *v.values[3], *v.values[4], *v.values[5]);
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
        const char* open = state_ == State::spline ? "SPLINE without ENDSPLINE"
                           : state_ == State::nurbs ? "NURBS without ENDNURBS"
                                                    : nullptr;
        if (open) throw ProgramError(block_at_, open);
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

bool KrlInterpreter::read_statement() {
  while (std::getline(in_, line_)) {
    ++at_.line;
    const std::size_t first = line_.find_first_not_of(" \t\r");
    if (first != std::string::npos && line_[first] == '&') {
      if (state_ != State::before_def) fail(static_cast<int>(first) + 1, "& header lines must come before DEF");
      continue;  // &ACCESS, &REL, &PARAM: editor metadata
    }
    int bad = 0;
    tokens_ = lex_krl_line(line_, bad);
    pos_ = 0;
    if (bad) fail(bad, fmt::format("unexpected character '{}'", line_[bad - 1]));
    if (!tokens_.empty()) return true;
  }
  return false;
}

SourceLocation KrlInterpreter::location(int column) const {
  SourceLocation l = at_;
  l.line = std::max(l.line, 1);
  l.column = column;
  return l;
}
SourceLocation KrlInterpreter::location(const KrlToken& t) const { return location(t.column); }
void KrlInterpreter::fail(int column, const std::string& message) const { throw ProgramError(location(column), message); }
void KrlInterpreter::fail(const KrlToken& t, const std::string& message) const { fail(t.column, message); }

const KrlToken* KrlInterpreter::peek() const { return pos_ < tokens_.size() ? &tokens_[pos_] : nullptr; }

int KrlInterpreter::end_column() const {
  if (tokens_.empty()) return 1;
  const KrlToken& last = tokens_.back();  // an #enum's text leaves out its '#'
  return last.column + static_cast<int>(last.text.size()) + (last.kind == Kind::enum_literal ? 1 : 0);
}

const KrlToken& KrlInterpreter::upcoming() {
  if (pos_ < tokens_.size()) return tokens_[pos_];
  end_token_ = {Kind::punct, "", 0, end_column()};
  return end_token_;
}

const KrlToken& KrlInterpreter::take(const char* expected) {
  if (pos_ >= tokens_.size()) fail(end_column(), fmt::format("expected {} at the end of the line", expected));
  return tokens_[pos_++];
}

bool KrlInterpreter::take_punct(char c) {
  const KrlToken* t = peek();
  if (t && t->kind == Kind::punct && t->text[0] == c) {
    ++pos_;
    return true;
  }
  return false;
}

void KrlInterpreter::expect_punct(char c, const char* what) {
  const KrlToken& t = take(what);
  if (t.kind != Kind::punct || t.text[0] != c) fail(t, fmt::format("expected {}, found '{}'", what, t.text));
}

void KrlInterpreter::expect_end(const char* after) {
  if (const KrlToken* t = peek()) fail(*t, fmt::format("unexpected '{}' after {}", t->text, after));
}

double KrlInterpreter::number(const char* what) {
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

void KrlInterpreter::emit(RobotPayload payload, const KrlToken& at, bool approximated) {
  emit(std::move(payload), location(at), approximated);
}

void KrlInterpreter::emit(RobotPayload payload, const SourceLocation& at, bool approximated) {
  RobotBlock b{std::move(payload), at, modal_};
  b.modal.approximated = approximated;
  pending_ = std::move(b);
}

void KrlInterpreter::execute() {
  const KrlToken& head = tokens_[0];
  switch (state_) {
    case State::before_def:
      if (head.kind != Kind::name || head.text != "DEF")
        fail(head, fmt::format("the program must begin with DEF name(), found '{}'", head.text));
      ++pos_;
      {
        const KrlToken& name = take("the program name");
        if (name.kind != Kind::name) fail(name, "expected the program name after DEF");
        program_name_ = name.text;
      }
      expect_punct('(', "'(' after the program name");
      if (const KrlToken* t = peek(); t && !(t->kind == Kind::punct && t->text == ")"))
        fail(*t, "program parameters are not supported: DEF name()");
      expect_punct(')', "')'");
      expect_end("DEF name()");
      state_ = State::body;
      return;
    case State::body: execute_body(); return;
    case State::spline: execute_spline_point(); return;
    case State::nurbs: execute_nurbs_line(); return;
    case State::finished: return;
  }
}

void KrlInterpreter::execute_body() {
  const KrlToken& head = tokens_[0];
  if (head.kind == Kind::name && head.text.front() == '$') return assign_system();
  if (head.kind != Kind::name) fail(head, fmt::format("expected a statement, found '{}'", head.text));
  const std::string& w = head.text;
  if (w == "END") {
    ++pos_;
    expect_end("END");
    check_rest_after_end();
    state_ = State::finished;
    return;
  }
  if (w == "DECL") return declare();
  if (w == "PTP") return motion_ptp();
  if (w == "LIN") return motion_lin();
  if (w == "CIRC") return motion_circ();
  if (w == "WAIT") return wait();
  if (w == "SPLINE") {
    ++pos_;
    expect_end("SPLINE");
    block_at_ = location(head);
    spline_ = {};
    state_ = State::spline;
    return;
  }
  if (w == "NURBS") {
    ++pos_;
    const KrlToken& kw = take("DEGREE");
    if (kw.kind != Kind::name || kw.text != "DEGREE") fail(kw, "expected DEGREE n after NURBS");
    const KrlToken& at = upcoming();
    const double degree = number("the degree");
    if (degree != std::floor(degree) || degree < 1 || degree > planner::Nurbs::max_degree)
      fail(at, fmt::format("the NURBS degree must be an integer in 1..{}", planner::Nurbs::max_degree));
    expect_end("NURBS DEGREE n");
    block_at_ = location(head);
    nurbs_ = {};
    nurbs_.degree = static_cast<int>(degree);
    nurbs_has_knots_ = false;
    state_ = State::nurbs;
    return;
  }
  if (w == "SPL" || w == "SLIN" || w == "SCIRC") fail(head, fmt::format("{} outside SPLINE ... ENDSPLINE", w));
  if (w == "ENDSPLINE") fail(head, "ENDSPLINE without SPLINE");
  if (w == "NCP" || w == "KNOTS" || w == "ENDNURBS") fail(head, fmt::format("{} outside NURBS ... ENDNURBS", w));
  if (w == "DEF" || w == "DEFFCT" || w == "DEFDAT" || w == "GLOBAL") fail(head, "nested DEF is not supported");
  if (type_of(w)) fail(head, fmt::format("declare {} variables with DECL {} name", w, w));
  if (control_flow().count(w)) fail(head, fmt::format("{} is not supported: KRL control flow is outside the subset", w));
  if (tokens_.size() > 1 && tokens_[1].kind == Kind::punct && tokens_[1].text == "(")
    fail(head, fmt::format("calls ({}(...)) are not supported", w));
  if (tokens_.size() > 1 && tokens_[1].kind == Kind::punct && tokens_[1].text == "=") return assign_variable();
  if (variables_.count(w.substr(0, w.find('.')))) return assign_variable();
  fail(head, fmt::format("unknown statement '{}'", w));
}

void KrlInterpreter::check_rest_after_end() {
  while (std::getline(in_, line_)) {
    ++at_.line;
    int bad = 0;
    tokens_ = lex_krl_line(line_, bad);
    if (bad) fail(bad, fmt::format("unexpected character '{}'", line_[bad - 1]));
    if (tokens_.empty()) continue;
    if (tokens_[0].kind == Kind::name && tokens_[0].text == "DEF")
      fail(tokens_[0], "local subroutines (a second DEF) are not supported");
    fail(tokens_[0], "statement after END");
  }
}

// ---- values ----

KrlValue KrlInterpreter::aggregate(std::optional<Type> expected) {
  const KrlToken& open = tokens_[pos_ - 1];
  // Optional KUKA type prefix: {E6POS: X 1, ...}
  if (pos_ + 1 < tokens_.size() && tokens_[pos_].kind == Kind::name && tokens_[pos_ + 1].kind == Kind::punct &&
      tokens_[pos_ + 1].text == ":") {
    const KrlToken& t = tokens_[pos_];
    const auto named = type_of(t.text);
    if (!named) fail(t, fmt::format("{} is not a supported structure type (POS, E6POS, FRAME, AXIS, E6AXIS)", t.text));
    if (expected && !compatible(*expected, *named))
      fail(t, fmt::format("a {} value cannot be given to a {}", t.text, type_name(*expected)));
    if (!expected) expected = named;
    pos_ += 2;
  }
  KrlValue v;
  int axis_family = expected ? int(is_axis(*expected)) : -1;  // -1: not known yet
  bool any = false;
  while (!take_punct('}')) {
    if (any) expect_punct(',', "',' or '}'");
    const KrlToken& key = take("a component name");
    if (key.kind != Kind::name) fail(key, fmt::format("expected a component name, found '{}'", key.text));
    int index = -1;
    bool axis_key = false, external = false;
    for (int i = 0; i < 6; ++i) {
      if (key.text == pose_keys[i]) index = i;
      if (key.text == axis_keys[i]) index = i, axis_key = true;
      if (key.text == external_keys[i]) index = i, external = true;
    }
    const bool is_st = key.text == "S" || key.text == "T";
    if (index < 0 && !is_st) fail(key, fmt::format("unknown component '{}'", key.text));
    if (!external) {
      const bool key_axis = axis_key;
      if (axis_family >= 0 && axis_family != int(key_axis))
        fail(key, fmt::format("component {} does not belong to {}", key.text,
                              expected ? type_name(*expected) : (axis_family ? "AXIS" : "POS")));
      axis_family = int(key_axis);
    }
    const double x = number(key.text.c_str());
    if (!std::isfinite(x)) fail(key, fmt::format("{} is not finite", key.text));
    if (external) {
      if (x != 0.0) fail(key, fmt::format("external axis {} is not supported: this machine has none", key.text));
    } else if (is_st) {
      if (expected == Type::frame) fail(key, "a FRAME has no S and T");
      if (x != std::floor(x) || x < 0 || x > 255) fail(key, fmt::format("{} must be an integer 0..255", key.text));
      (key.text == "S" ? v.status : v.turn) = static_cast<int>(x);
    } else {
      v.values[index] = x;
    }
    any = true;
  }
  if (!any) fail(open, "empty aggregate");
  v.type = expected ? *expected : (axis_family == 1 ? Type::axis : Type::pos);
  return v;
}

KrlValue KrlInterpreter::value(std::optional<Type> expected, const char* what) {
  const KrlToken& t = take(what);
  if (t.kind == Kind::punct && t.text == "{") return aggregate(expected);
  if (t.kind == Kind::name) {
    if (t.text == "$NULLFRAME") {
      KrlValue v;
      v.type = Type::frame;
      v.values.fill(0.0);
      return v;
    }
    if (t.text.front() == '$') fail(t, fmt::format("system variable {} is not supported here", t.text));
    const auto found = variables_.find(t.text);
    if (found == variables_.end()) fail(t, fmt::format("unknown variable '{}'", t.text));
    if (expected && !compatible(*expected, found->second.type))
      fail(t, fmt::format("{} is of type {}, expected {}", t.text, type_name(found->second.type), type_name(*expected)));
    return found->second;
  }
  fail(t, fmt::format("expected {}, found '{}'", what, t.text));
}

void KrlInterpreter::declare() {
  ++pos_;
  const KrlToken& type_token = take("a type");
  const auto type = type_of(type_token.text);
  if (type_token.kind != Kind::name || !type)
    fail(type_token, fmt::format("DECL of {} is not supported: POS, E6POS, FRAME, AXIS or E6AXIS", type_token.text));
  const KrlToken& name = take("a variable name");
  if (name.kind != Kind::name || name.text.front() == '$' || name.text.find('.') != std::string::npos)
    fail(name, fmt::format("'{}' is not a variable name", name.text));
  if (variables_.count(name.text)) fail(name, fmt::format("{} is declared twice", name.text));
  if (const KrlToken* t = peek(); t && t->kind == Kind::punct && t->text == "[")
    fail(*t, "arrays are not supported");
  KrlValue v;
  v.type = *type;
  if (take_punct('=')) {
    v = value(type, "a value");
    v.type = *type;
  }
  expect_end("the declaration");
  variables_[name.text] = v;
}

void KrlInterpreter::assign_variable() {
  const KrlToken& target = take("a variable");
  const std::string base = target.text.substr(0, target.text.find('.'));
  const auto found = variables_.find(base);
  if (found == variables_.end()) fail(target, fmt::format("unknown variable '{}'", base));
  KrlValue& var = found->second;
  expect_punct('=', "'='");
  if (base.size() == target.text.size()) {
    KrlValue v = value(var.type, "a value");
    v.type = var.type;
    if (var.type == Type::frame && (v.status || v.turn)) v.status.reset(), v.turn.reset();
    var = v;
  } else {
    const std::string part = target.text.substr(base.size() + 1);
    const double x = number(part.c_str());
    bool done = false;
    for (int i = 0; i < 6; ++i) {
      if ((is_axis(var.type) ? axis_keys[i] : pose_keys[i]) == part) var.values[i] = x, done = true;
    }
    if (!is_axis(var.type) && var.type != Type::frame && (part == "S" || part == "T")) {
      (part == "S" ? var.status : var.turn) = static_cast<int>(x);
      done = true;
    }
    if (!done) fail(target, fmt::format("{} has no component {}", type_name(var.type), part));
  }
  expect_end("the assignment");
}

void KrlInterpreter::assign_system() {
  const KrlToken& var = take("a system variable");
  std::string name = var.text;
  int index = 0;
  if (name == "$VEL_AXIS" || name == "$ACC_AXIS") {
    expect_punct('[', "'[' and the axis number");
    const KrlToken& at = upcoming();
    const double i = number("the axis number");
    if (i != std::floor(i) || i < 1 || i > 6) fail(at, fmt::format("{} index must be 1..6", name));
    index = static_cast<int>(i);
    expect_punct(']', "']'");
  } else if (const KrlToken* t = peek(); t && t->kind == Kind::punct && t->text == "[") {
    fail(var, fmt::format("system variable {} is not supported", name));
  }
  expect_punct('=', "'='");
  const auto positive = [&](const char* what) {
    const KrlToken& at = upcoming();
    const double x = number(what);
    if (!(x > 0) || !std::isfinite(x)) fail(at, fmt::format("{} must be > 0", name));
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
    const KrlToken& at = upcoming();
    const double pct = number("a percentage");
    if (!(pct > 0) || pct > 100) fail(at, fmt::format("{}[{}] must be in (0, 100] percent", name, index));
    (name == "$VEL_AXIS" ? modal_.vel_axis_pct : modal_.acc_axis_pct)[index - 1] = pct;
  } else if (name == "$APO.CDIS") {
    const KrlToken& at = upcoming();
    const double d = number("a distance in mm");
    if (!(d >= 0) || !std::isfinite(d)) fail(at, "$APO.CDIS must be >= 0 mm");
    modal_.apo_cdis_mm = d;
  } else if (name == "$TOOL" || name == "$BASE") {
    const KrlToken& at = upcoming();
    const KrlValue v = value(Type::frame, "a FRAME");
    for (int i = 0; i < 6; ++i)
      if (!v.values[i]) fail(at, fmt::format("{} needs all of X Y Z A B C", name));
    (name == "$TOOL" ? modal_.tool : modal_.base) = frame_of(v);
  } else if (name == "$ORI_TYPE" || name == "$CIRC_TYPE") {
    const KrlToken& e = take("an #enum value");
    if (e.kind != Kind::enum_literal) fail(e, fmt::format("expected an #enum value for {}", name));
    if (name == "$ORI_TYPE") {
      const auto mode = orientation_of(e.text);
      if (!mode)
        fail(e, fmt::format("$ORI_TYPE #{} is not supported: #CONSTANT, #VAR, #FIXED_ORIENT, #Z_POSE, "
                            "#Z_POSE_NO_SPIN, #FULL_POSE or #X_TANGENT_POSE",
                            e.text));
      modal_.orientation = *mode;
    } else {
      if (e.text != "BASE" && e.text != "PATH") fail(e, fmt::format("$CIRC_TYPE #{} is not #BASE or #PATH", e.text));
      modal_.circ_type = e.text == "BASE" ? CircType::base : CircType::path;
    }
  } else {
    fail(var, fmt::format("system variable {} is not supported", name));
  }
  expect_end("the assignment");
}

// ---- motions ----

bool KrlInterpreter::take_approximation() {
  const KrlToken* t = peek();
  if (!t) return false;
  if (t->kind == Kind::name && t->text == "C_DIS") {
    ++pos_;
    return true;
  }
  if (t->kind == Kind::name && (t->text == "C_PTP" || t->text == "C_VEL" || t->text == "C_ORI" || t->text == "C_SPL"))
    fail(*t, fmt::format("{} approximation is not supported: use C_DIS with $APO.CDIS", t->text));
  return false;
}

void KrlInterpreter::fill_from_current(KrlValue& v, const KrlToken& at) {
  const bool complete = v.values[0] && v.values[1] && v.values[2] && v.values[3] && v.values[4] && v.values[5];
  if (complete) return;
  if (is_axis(v.type)) {
    if (!axes_) fail(at, "a partial AXIS target needs a joint target before it");
    for (int i = 0; i < 6; ++i)
      if (!v.values[i]) v.values[i] = (*axes_)[i];
  } else {
    if (!cartesian_) fail(at, "a partial Cartesian target needs a complete Cartesian target before it");
    for (int i = 0; i < 6; ++i)
      if (!v.values[i]) v.values[i] = cartesian_->values[i];
  }
}

RobotPose KrlInterpreter::cartesian_target(const char* what) {
  const KrlToken& at = upcoming();
  KrlValue v = value(Type::pos, what);
  fill_from_current(v, at);
  cartesian_ = v;
  axes_.reset();
  return {frame_of(v), v.status, v.turn};
}

void KrlInterpreter::motion_ptp() {
  const KrlToken& head = take("PTP");
  const KrlToken& at = upcoming();
  KrlValue v = value(std::nullopt, "a target");
  fill_from_current(v, at);
  PtpMove move;
  if (is_axis(v.type)) {
    JointTarget j;
    for (int i = 0; i < 6; ++i) j.deg[i] = *v.values[i];
    axes_ = j.deg;
    cartesian_.reset();
    move.target = j;
  } else {
    cartesian_ = v;
    axes_.reset();
    move.target = RobotPose{frame_of(v), v.status, v.turn};
  }
  const bool approx = take_approximation();
  expect_end("the PTP target");
  emit(move, head, approx);
}

void KrlInterpreter::motion_lin() {
  const KrlToken& head = take("LIN");
  require_path_settings(head, "LIN", false);
  LinMove move{cartesian_target("a Cartesian target")};
  const bool approx = take_approximation();
  expect_end("the LIN target");
  emit(move, head, approx);
}

void KrlInterpreter::motion_circ() {
  const KrlToken& head = take("CIRC");
  require_path_settings(head, "CIRC", true);
  CircMove move;
  // Both points take what they leave out from the start, not the target from the auxiliary point.
  const std::optional<KrlValue> start = cartesian_;
  move.aux = cartesian_target("the auxiliary point");
  cartesian_ = start;
  expect_punct(',', "',' and the target");
  move.target = cartesian_target("the target");
  move.angle_deg = optional_circular_angle();
  const bool approx = take_approximation();
  expect_end("the CIRC target");
  emit(move, head, approx);
}

void KrlInterpreter::require_path_settings(const KrlToken& head, const char* motion, bool needs_position) const {
  if (!modal_.vel_cp_mm_s) fail(head, fmt::format("{} needs $VEL.CP (set it before the first path motion)", motion));
  if (needs_position && !cartesian_)
    fail(head, fmt::format("{} needs a Cartesian position before it (a Cartesian PTP or LIN)", motion));
}

std::optional<double> KrlInterpreter::optional_circular_angle() {
  if (!take_punct(',')) return std::nullopt;
  const KrlToken& ca = take("CA");
  if (ca.kind != Kind::name || ca.text != "CA") fail(ca, "expected CA angle after the target");
  const double angle = number("the circular angle");
  if (angle == 0.0) fail(ca, "CA 0 is not a circle");
  if (std::abs(angle) > max_circular_angle_deg)
    fail(ca, fmt::format("CA must be within +-{} degrees", max_circular_angle_deg));
  return angle;
}

void KrlInterpreter::wait() {
  const KrlToken& head = take("WAIT");
  const KrlToken& sec = take("SEC");
  if (sec.kind != Kind::name || sec.text != "SEC")
    fail(sec, "WAIT FOR (conditions) is not supported: only WAIT SEC t");
  const KrlToken& at = upcoming();
  const double t = number("the time in s");
  if (!(t >= 0) || !std::isfinite(t)) fail(at, "WAIT SEC needs a time >= 0 s");
  expect_end("WAIT SEC t");
  emit(WaitTime{t}, head, false);
}

void KrlInterpreter::execute_spline_point() {
  const KrlToken& head = take("a spline statement");
  if (head.kind == Kind::name && head.text == "ENDSPLINE") {
    const bool approx = take_approximation();
    expect_end("ENDSPLINE");
    if (spline_.points.empty()) fail(head, "SPLINE without points");
    state_ = State::body;
    emit(std::move(spline_), block_at_, approx);
    return;
  }
  if (head.kind == Kind::name && head.text.front() == '$') {
    pos_ = 0;
    return assign_system();
  }
  SplinePoint p;
  p.source = location(head);
  if (head.text == "SPL") {
    p.kind = SplineSegmentKind::spl;
  } else if (head.text == "SLIN") {
    p.kind = SplineSegmentKind::slin;
  } else if (head.text == "SCIRC") {
    p.kind = SplineSegmentKind::scirc;
  } else {
    fail(head, fmt::format("only SPL, SLIN, SCIRC and system variable assignments may stand in a SPLINE, found '{}'",
                           head.text));
  }
  require_path_settings(head, "SPLINE", true);
  if (p.kind == SplineSegmentKind::scirc) {
    const std::optional<KrlValue> start = cartesian_;
    p.aux = cartesian_target("the auxiliary point");
    cartesian_ = start;
    expect_punct(',', "',' and the target");
  }
  p.target = cartesian_target("a Cartesian target");
  if (p.kind == SplineSegmentKind::scirc) p.angle_deg = optional_circular_angle();
  expect_end("the spline point");
  spline_.points.push_back(std::move(p));
}

void KrlInterpreter::execute_nurbs_line() {
  const KrlToken& head = take("a NURBS statement");
  if (head.kind == Kind::name && head.text == "ENDNURBS") {
    const bool approx = take_approximation();
    expect_end("ENDNURBS");
    finish_nurbs();
    state_ = State::body;
    emit(std::move(nurbs_), block_at_, approx);
    return;
  }
  if (head.kind == Kind::name && head.text == "NCP") {
    if (nurbs_has_knots_) fail(head, "NCP after KNOTS: give every control pose first");
    require_path_settings(head, "NURBS", true);
    const KrlToken& at = upcoming();
    KrlValue v = value(Type::frame, "a control pose {X, Y, Z [, A, B, C]}");
    if (!v.values[0] || !v.values[1] || !v.values[2]) fail(at, "a control pose needs X, Y and Z");
    const bool has_abc = v.values[3] || v.values[4] || v.values[5];
    if (has_abc && !(v.values[3] && v.values[4] && v.values[5])) fail(at, "a control pose gives all of A B C or none");
    if (nurbs_.target_orientation) fail(head, "only the last control pose may give A B C");
    const Eigen::Vector3d p(*v.values[0], *v.values[1], *v.values[2]);
    if (nurbs_.control_points.empty()) {
      const Eigen::Vector3d here(*cartesian_->values[0], *cartesian_->values[1], *cartesian_->values[2]);
      if ((p - here).norm() > same_point_mm)
        fail(at, fmt::format("the first control point must be the current position X{:.4f} Y{:.4f} Z{:.4f}",
                             here.x(), here.y(), here.z()));
    }
    double w = 1.0;
    if (const KrlToken* t = peek(); t && t->kind == Kind::name && t->text == "W") {
      ++pos_;
      const KrlToken& wat = upcoming();
      w = number("the weight");
      if (!(w > 0) || !std::isfinite(w)) fail(wat, "a NURBS weight must be > 0");
    }
    expect_end("the control pose");
    nurbs_.control_points.push_back(p);
    nurbs_.weights.push_back(w);
    // The curve ends on its last control point (clamped knots): that is the next motion's start.
    for (int i = 0; i < 3; ++i) cartesian_->values[i] = v.values[i];
    if (has_abc) {
      nurbs_.target_orientation = Eigen::Quaterniond(frame_of(v).linear());
      for (int i = 3; i < 6; ++i) cartesian_->values[i] = v.values[i];
    }
    return;
  }
  if (head.kind == Kind::name && head.text == "KNOTS") {
    do {
      nurbs_.knots.push_back(number("a knot"));
    } while (take_punct(','));
    expect_end("the knots");
    nurbs_has_knots_ = true;
    return;
  }
  fail(head, fmt::format("only NCP, KNOTS and ENDNURBS may stand in a NURBS block, found '{}'", head.text));
}

void KrlInterpreter::finish_nurbs() {
  try {
    planner::Nurbs check(nurbs_.degree, nurbs_.control_points, nurbs_.weights, nurbs_.knots);
  } catch (const std::invalid_argument& e) {
    fail(tokens_[0], e.what());
  }
}

}  // namespace nurbsd::interp::krl
