#include "interp/GcodeInterpreter.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "interp/ArcCentre.hpp"

namespace nurbsd::interp {

namespace {

constexpr std::size_t max_line_length = 65536;
constexpr double same_point_mm = 1e-4;  // "the first control point is the current position"
constexpr const char* axis_letters = "XYZ";
constexpr const char* offset_letters = "IJK";

std::string format_point(const Eigen::Vector3d& p) {
  return fmt::format("X{:.4f} Y{:.4f} Z{:.4f}", p.x(), p.y(), p.z());
}

std::string format_at(const SourceLocation& at) { return fmt::format("{}:{}", at.line, at.column); }

}  // namespace

GcodeInterpreter::GcodeInterpreter(std::istream& program, std::string file_name,
                                   InterpreterSettings settings)
    : in_(program), settings_(std::move(settings)), position_(settings_.start_mm) {
  line_at_.file = std::make_shared<const std::string>(std::move(file_name));
  auto g54 = settings_.work_offsets.find(54);
  if (g54 != settings_.work_offsets.end()) modal_.work_offset_mm = g54->second;
}

std::optional<MotionBlock> GcodeInterpreter::next_block() {
  if (failure_) throw *failure_;
  while (next_pending_ == pending_.size()) {
    pending_.clear();
    next_pending_ = 0;
    if (finished_) return std::nullopt;
    try {
      if (!read_line()) {
        check_end_of_program();
        finished_ = true;
      }
    } catch (const ProgramError& e) {
      failure_ = e;
      pending_.clear();
      throw;
    }
  }
  return std::move(pending_[next_pending_++]);
}

bool GcodeInterpreter::read_line() {
  if (!std::getline(in_, line_)) return false;
  ++line_at_.line;
  line_at_.column = 1;
  if (line_.size() > max_line_length)
    throw ProgramError(line_at_, fmt::format("line is longer than {} characters", max_line_length));
  lexer_.lex(line_, line_at_, parameters_, settings_.block_delete, lexed_);
  execute_line();
  return true;
}

void GcodeInterpreter::check_end_of_program() {
  if (nurbs_.active())
    throw ProgramError(nurbs_.started_at(),
                       fmt::format("the program ends inside this G6.2 curve: it needs {} knot-only "
                                   "K blocks to end, {} given",
                                   nurbs_.order(), nurbs_.end_knots()));
  if (uniform_nurbs_.active())
    throw ProgramError(uniform_nurbs_.started_at(),
                       "the program ends inside this G5.2 spline: expected G5.3 to end it");
}

void GcodeInterpreter::execute_line() {
  if (lexed_.percent) {
    // A leading % opens the program, the next one closes it.
    if (seen_content_) {
      check_end_of_program();
      finished_ = true;
    }
    seen_content_ = true;
    return;
  }
  if (lexed_.block_deleted || lexed_.empty()) return;
  seen_content_ = true;
  if (!lexed_.words.empty()) {
    block_.decode(lexed_, line_at_);
    if (nurbs_.active())
      continue_nurbs();
    else if (uniform_nurbs_.active())
      continue_uniform_nurbs();
    else
      execute_ordinary();
    if (const Word* unused = block_.first_untaken())
      throw ProgramError(block_.at(*unused),
                         fmt::format("{} is not used by any code on this line", unused->text));
  }
  for (const ParameterAssignment& a : lexed_.assignments) parameters_.set(a.index, a.value);
}

int GcodeInterpreter::integer_word(const Word& w, int min, int max, const char* what) const {
  if (!(w.value >= min && w.value <= max) || w.value != std::floor(w.value))
    throw ProgramError(block_.at(w),
                       fmt::format("{}: {} is out of range, expected an integer from {} to {}", what,
                                   w.text, min, max));
  return static_cast<int>(w.value);
}

void GcodeInterpreter::emit(MotionPayload payload, const SourceLocation& at) {
  pending_.push_back(MotionBlock{std::move(payload), at, modal_.snapshot()});
}

void GcodeInterpreter::emit_event(EventKind kind, double value, const Word& word) {
  emit(MachineEvent{kind, value}, block_.at(word));
}

void GcodeInterpreter::require_feed(const SourceLocation& at, const char* name) const {
  if (modal_.feed_per_min <= 0)
    throw ProgramError(at, fmt::format("{} needs a feed rate: program F (units per minute) before "
                                       "or on this line",
                                       name));
}

Eigen::Vector3d GcodeInterpreter::target_from(const Eigen::Vector3d& base, const char* user) {
  Eigen::Vector3d target = base;
  for (int i = 0; i < 3; ++i) {
    if (const Word* w = block_.take(axis_letters[i], user)) {
      double v = w->value * modal_.mm_per_unit();
      target[i] = modal_.absolute ? v : base[i] + v;
    }
  }
  return target;
}

// The RS274/NGC order of execution within a line.
void GcodeInterpreter::execute_ordinary() {
  using G = CodeGroup;
  // G94 is the only feed mode (G93 and G95 are refused by the code table): nothing to change.
  if (const Word* f = block_.take('F', "F")) {
    if (f->value < 0) throw ProgramError(block_.at(*f), fmt::format("feed rate {} is negative", f->text));
    modal_.feed_per_min = f->value;
  }
  if (const CodeWord& c = block_.code(G::spindle_mode))
    emit_event(c.key == 960 ? EventKind::constant_surface_speed : EventKind::constant_rpm, 0, *c.word);
  if (const Word* s = block_.take('S', "S")) {
    if (s->value < 0) throw ProgramError(block_.at(*s), fmt::format("spindle speed {} is negative", s->text));
    emit_event(EventKind::spindle_speed, s->value, *s);
  }
  if (const Word* t = block_.take('T', "T")) {
    modal_.selected_tool = integer_word(*t, 0, 99999, "tool number");
    emit_event(EventKind::tool_select, modal_.selected_tool, *t);
  }
  if (const CodeWord& c = block_.code(G::tool_change)) {
    modal_.loaded_tool = modal_.selected_tool;
    emit_event(EventKind::tool_change, modal_.loaded_tool, *c.word);
  }
  if (const CodeWord& c = block_.code(G::spindle)) {
    EventKind kind = c.key == 3   ? EventKind::spindle_clockwise
                     : c.key == 4 ? EventKind::spindle_counter_clockwise
                                  : EventKind::spindle_stop;
    emit_event(kind, 0, *c.word);
  }
  for (const CodeWord* c : {&block_.code(G::coolant), &block_.second_coolant()}) {
    if (!*c) continue;
    EventKind kind = c->key == 7   ? EventKind::coolant_mist
                     : c->key == 8 ? EventKind::coolant_flood
                                   : EventKind::coolant_off;
    emit_event(kind, 0, *c->word);
  }
  if (const CodeWord& c = block_.code(G::output)) set_output(c);
  const CodeWord& non_modal = block_.code(G::non_modal);
  if (non_modal && non_modal.key == 40) {
    const Word* p = block_.take('P', "G4");
    if (!p) throw ProgramError(block_.at(*non_modal.word), "G4 needs P, the dwell time in seconds");
    if (p->value < 0) throw ProgramError(block_.at(*p), fmt::format("dwell time {} is negative", p->text));
    emit(Dwell{p->value}, block_.at(*non_modal.word));
  }
  if (const CodeWord& c = block_.code(G::plane))
    modal_.plane = c.key == 170 ? Plane::xy : c.key == 180 ? Plane::zx : Plane::yz;
  if (const CodeWord& c = block_.code(G::units)) modal_.inches = c.key == 200;
  // G40: cutter compensation is never active, so there is nothing to cancel.
  if (const CodeWord& c = block_.code(G::tool_length)) set_tool_length(c);
  if (const CodeWord& c = block_.code(G::work_offset)) set_work_offset(c);
  if (const CodeWord& c = block_.code(G::path_control)) {
    modal_.blend_tolerance_mm.reset();
    if (c.key == 610) {
      modal_.path_mode = PathMode::exact_stop;
    } else {
      modal_.path_mode = PathMode::blend;
      if (const Word* p = block_.take('P', "G64")) {
        if (p->value < 0)
          throw ProgramError(block_.at(*p), fmt::format("blend tolerance {} is negative", p->text));
        modal_.blend_tolerance_mm = p->value * modal_.mm_per_unit();
      }
    }
  }
  if (const CodeWord& c = block_.code(G::distance)) modal_.absolute = c.key == 900;
  if (const CodeWord& c = block_.code(G::arc_distance)) modal_.arc_centre_absolute = c.key == 901;
  if (non_modal && non_modal.key == 53)
    throw ProgramError(block_.at(*non_modal.word), "G5.3 without a G5.2 spline to end");
  execute_motion(block_.code(G::motion));
  if (const CodeWord& c = block_.code(G::stop)) {
    EventKind kind = c.key == 0 || c.key == 60 ? EventKind::pause
                     : c.key == 1             ? EventKind::optional_pause
                                              : EventKind::program_end;
    emit_event(kind, c.key, *c.word);
    if (kind == EventKind::program_end) finished_ = true;
  }
}

// M62/M63 (with the motion) and M64/M65 (at once) P: both switch the output where the program stands.
void GcodeInterpreter::set_output(const CodeWord& code) {
  static constexpr const char* names[] = {"M62", "M63", "M64", "M65"};
  const char* name = names[code.key - 62];
  const Word* p = block_.take('P', name);
  if (!p) throw ProgramError(block_.at(*code.word), fmt::format("{} needs P, the output number", name));
  const int output = integer_word(*p, 0, 31, "output number");
  emit_event(code.key % 2 == 0 ? EventKind::output_on : EventKind::output_off, output, *p);
}

void GcodeInterpreter::set_tool_length(const CodeWord& code) {
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  if (code.key == 430) {
    const Word* h = block_.take('H', "G43");
    int tool = h ? integer_word(*h, 0, 99999, "tool number") : modal_.loaded_tool;
    if (tool != 0) {
      auto found = settings_.tool_lengths_mm.find(tool);
      if (found == settings_.tool_lengths_mm.end())
        throw ProgramError(block_.at(h ? *h : *code.word),
                           fmt::format("tool {} is not in the machine file's tool table", tool));
      offset.z() = found->second;
    }
  }
  // The machine does not move: the same machine position has new program coordinates.
  position_ += modal_.tool_offset_mm - offset;
  modal_.tool_offset_mm = offset;
}

void GcodeInterpreter::set_work_offset(const CodeWord& code) {
  auto found = settings_.work_offsets.find(code.key / 10);
  if (found == settings_.work_offsets.end())
    throw ProgramError(block_.at(*code.word),
                       fmt::format("work offset {} is not defined in the machine file", code.word->text));
  position_ += modal_.work_offset_mm - found->second;
  modal_.work_offset_mm = found->second;
  modal_.work_offset_code = code.key / 10;
}

void GcodeInterpreter::execute_motion(const CodeWord& code) {
  if (code) {
    switch (code.key) {
      case 0: modal_.motion = MotionMode::rapid; break;
      case 10: modal_.motion = MotionMode::linear; break;
      case 20: modal_.motion = MotionMode::arc_clockwise; break;
      case 30: modal_.motion = MotionMode::arc_counter_clockwise; break;
      case 52: begin_uniform_nurbs(code); return;
      case 62: begin_nurbs(code); return;
      case 800:
        modal_.motion = MotionMode::none;
        if (block_.has_axis())
          throw ProgramError(block_.at(*code.word), "G80 cancels motion: axis words cannot go with it");
        return;
    }
  }
  SourceLocation at = code ? block_.at(*code.word) : block_.at_start();
  bool arc_words = block_.peek('I') || block_.peek('J') || block_.peek('K') || block_.peek('R');
  switch (modal_.motion) {
    case MotionMode::none:
      if (block_.has_axis()) {
        const Word* axis = block_.first_axis();
        throw ProgramError(block_.at(*axis), fmt::format("{} with no motion mode active: program G0, "
                                                         "G1, G2 or G3 first",
                                                         axis->text));
      }
      return;
    case MotionMode::rapid:
    case MotionMode::linear: {
      if (!block_.has_axis()) return;
      bool rapid = modal_.motion == MotionMode::rapid;
      if (!rapid) require_feed(at, "G1");
      Eigen::Vector3d end = target_from(position_, rapid ? "G0" : "G1");
      if (rapid)
        emit(RapidMove{end}, at);
      else
        emit(LinearMove{end}, at);
      position_ = end;
      return;
    }
    case MotionMode::arc_clockwise:
    case MotionMode::arc_counter_clockwise:
      if (!block_.has_axis() && !arc_words) return;
      bool clockwise = modal_.motion == MotionMode::arc_clockwise;
      execute_arc(clockwise, at, clockwise ? "G2" : "G3");
      return;
  }
}

void GcodeInterpreter::execute_arc(bool clockwise, const SourceLocation& at, const char* name) {
  require_feed(at, name);
  PlaneAxes axes = axes_of(modal_.plane);
  const char* plane_name = modal_.plane == Plane::xy ? "G17" : modal_.plane == Plane::zx ? "G18" : "G19";
  if (const Word* stray = block_.peek(offset_letters[axes.normal]))
    throw ProgramError(block_.at(*stray),
                       fmt::format("{} is not a centre offset in the {} plane: use {} and {}",
                                   stray->text, plane_name, offset_letters[axes.first],
                                   offset_letters[axes.second]));
  const Word* r = block_.take('R', name);
  const Word* i = block_.take(offset_letters[axes.first], name);
  const Word* j = block_.take(offset_letters[axes.second], name);
  if (r && (i || j))
    throw ProgramError(block_.at(*r), fmt::format("{} takes either R or a centre {} {}, not both",
                                                  name, offset_letters[axes.first], offset_letters[axes.second]));
  if (!r && !i && !j)
    throw ProgramError(at, fmt::format("{} needs a centre ({} {}) or a radius (R)", name,
                                       offset_letters[axes.first], offset_letters[axes.second]));
  int turns = 1;
  if (const Word* p = block_.take('P', name)) turns = integer_word(*p, 1, 1000000, "number of arc turns");
  Eigen::Vector3d start = position_;
  Eigen::Vector3d end = target_from(position_, name);
  Eigen::Vector2d start2(start[axes.first], start[axes.second]);
  Eigen::Vector2d end2(end[axes.first], end[axes.second]);
  ArcTolerances tol = arc_tolerances(modal_.inches);
  double unit = modal_.mm_per_unit();
  Eigen::Vector2d centre2;
  if (r) {
    centre2 = centre_from_radius(start2, end2, r->value * unit, clockwise, tol, block_.at(*r));
  } else {
    Eigen::Vector2d offset(i ? i->value * unit : 0.0, j ? j->value * unit : 0.0);
    centre2 = modal_.arc_centre_absolute ? offset : Eigen::Vector2d(start2 + offset);
    check_centre(start2, end2, centre2, tol, at);
  }
  ArcMove arc;
  arc.start = start;
  arc.end = end;
  arc.centre = start;
  arc.centre[axes.first] = centre2.x();
  arc.centre[axes.second] = centre2.y();
  arc.normal = Eigen::Vector3d::Unit(axes.normal);
  arc.direction = clockwise ? ArcDirection::clockwise : ArcDirection::counter_clockwise;
  arc.extra_turns = turns - 1;
  emit(std::move(arc), at);
  position_ = end;
}

const Word* GcodeInterpreter::foreign_word(std::string_view letters,
                                           std::initializer_list<int> g_keys) const {
  for (const Word& w : lexed_.words) {
    if (w.letter == 'G') {
      // decode() has checked that every G word is a known code.
      int key = static_cast<int>(std::lround(w.value * 10.0));
      if (std::find(g_keys.begin(), g_keys.end(), key) == g_keys.end()) return &w;
    } else if (w.letter == 'M' || letters.find(w.letter) == std::string_view::npos) {
      return &w;
    }
  }
  return nullptr;
}

void GcodeInterpreter::begin_nurbs(const CodeWord& code) {
  SourceLocation at = block_.at(*code.word);
  int order = 4;
  if (const Word* p = block_.take('P', "G6.2"))
    order = settings_.nurbs_p_is_degree ? integer_word(*p, 1, 5, "NURBS degree (P is read as the degree)") + 1
                                        : integer_word(*p, 2, 6, "NURBS order");
  if (const Word* q = block_.take('Q', "G6.2")) emit_event(EventKind::nurbs_method, q->value, *q);
  require_feed(at, "G6.2");
  const Word* k = block_.take('K', "G6.2");
  if (!k) throw ProgramError(at, "G6.2 needs a knot K on every control point block");
  const Word* first_axis = block_.first_axis();
  Eigen::Vector3d point = target_from(position_, "G6.2");
  if ((point - position_).norm() > same_point_mm)
    throw ProgramError(block_.at(*first_axis),
                       fmt::format("the first NURBS control point ({}) must be the current position "
                                   "({})",
                                   format_point(point), format_point(position_)));
  const Word* r = block_.take('R', "G6.2");
  curve_modal_ = modal_.snapshot();
  nurbs_.begin(order, at);
  nurbs_.add_control_point(point, r ? r->value : 1.0, r ? block_.at(*r) : at, k->value, block_.at(*k));
}

void GcodeInterpreter::continue_nurbs() {
  const SourceLocation& started = nurbs_.started_at();
  if (const Word* w = foreign_word("KXYZR", {62})) {
    if (w == block_.code(CodeGroup::motion).word)
      throw ProgramError(block_.at(*w),
                         fmt::format("{} before the end of the G6.2 curve started at {}: it needs {} "
                                     "knot-only K blocks to end, {} given",
                                     w->text, format_at(started), nurbs_.order(), nurbs_.end_knots()));
    throw ProgramError(block_.at(*w),
                       fmt::format("{} inside the G6.2 curve started at {}: only K X Y Z R (and G6.2) "
                                   "may stand on its blocks",
                                   w->text, format_at(started)));
  }
  const Word* k = block_.take('K', "G6.2");
  const Word* r = block_.peek('R');
  if (block_.has_axis() || r) {
    if (nurbs_.ending())
      throw ProgramError(block_.at_start(),
                         fmt::format("control point after the end knots of the G6.2 curve started "
                                     "at {}: only K blocks may follow",
                                     format_at(started)));
    if (!k) throw ProgramError(block_.at_start(), "every NURBS control point needs its knot K");
    Eigen::Vector3d point = target_from(nurbs_.last_point(), "G6.2");
    block_.take('R', "G6.2");
    nurbs_.add_control_point(point, r ? r->value : 1.0, r ? block_.at(*r) : block_.at_start(),
                             k->value, block_.at(*k));
    return;
  }
  if (!k)
    throw ProgramError(block_.at_start(), fmt::format("a block inside the G6.2 curve started at {} "
                                                      "needs K (and X Y Z R for a control point)",
                                                      format_at(started)));
  if (nurbs_.add_end_knot(k->value, block_.at(*k))) {
    position_ = nurbs_.last_point();
    pending_.push_back(MotionBlock{nurbs_.take(), started, curve_modal_});
    modal_.motion = MotionMode::none;
  }
}

void GcodeInterpreter::begin_uniform_nurbs(const CodeWord& code) {
  SourceLocation at = block_.at(*code.word);
  int order = 3;
  if (const Word* l = block_.take('L', "G5.2")) order = integer_word(*l, 2, 6, "G5.2 order L");
  require_feed(at, "G5.2");
  const Word* p = block_.take('P', "G5.2");
  double weight = p ? p->value : 1.0;
  SourceLocation weight_at = p ? block_.at(*p) : at;
  curve_modal_ = modal_.snapshot();
  if (!block_.has_axis()) {
    uniform_nurbs_.begin(order, position_, weight, weight_at);
  } else {
    uniform_nurbs_.begin(order, position_, 1.0, at);
    uniform_nurbs_.add_control_point(target_from(position_, "G5.2"), weight, weight_at);
  }
}

void GcodeInterpreter::continue_uniform_nurbs() {
  const SourceLocation& started = uniform_nurbs_.started_at();
  const CodeWord& end = block_.code(CodeGroup::non_modal);
  if (const Word* w = foreign_word("XYZP", {52, 53}))
    throw ProgramError(block_.at(*w),
                       fmt::format("{} inside the G5.2 spline started at {}: expected control points "
                                   "X Y Z P, or G5.3 to end it",
                                   w->text, format_at(started)));
  if (end) {
    for (const Word& w : lexed_.words)
      if (&w != end.word)
        throw ProgramError(block_.at(w), fmt::format("{} on the G5.3 line: G5.3 stands alone", w.text));
    Eigen::Vector3d last = uniform_nurbs_.last_point();
    pending_.push_back(MotionBlock{uniform_nurbs_.finish(block_.at(*end.word)), started, curve_modal_});
    position_ = last;
    modal_.motion = MotionMode::none;  // as after G6.2 (and in LinuxCNC): the next move names its code
    return;
  }
  const Word* p = block_.take('P', "G5.2");
  if (!block_.has_axis())
    throw ProgramError(p ? block_.at(*p) : block_.at_start(),
                       "a G5.2 weight P needs a control point (X Y Z) on the same line");
  Eigen::Vector3d point = target_from(uniform_nurbs_.last_point(), "G5.2");
  uniform_nurbs_.add_control_point(point, p ? p->value : 1.0, p ? block_.at(*p) : block_.at_start());
}

}  // namespace nurbsd::interp
