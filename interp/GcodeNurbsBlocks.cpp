// GcodeInterpreter: the NURBS statements, Fanuc's G06.2 and LinuxCNC's G5.2 ... G5.3, whose
// blocks run over several lines until the curve is complete.

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "interp/GcodeInterpreter.hpp"

namespace nurbsd::interp {

namespace {

constexpr double same_point_mm = 1e-4;  // "the first control point is the current position"

std::string format_point(const Eigen::Vector3d& p) {
  return fmt::format("X{:.4f} Y{:.4f} Z{:.4f}", p.x(), p.y(), p.z());
}

std::string format_at(const SourceLocation& at) { return fmt::format("{}:{}", at.line, at.column); }

}  // namespace

// A curve's control points go to the planner as program points plus a translation: a rotated
// coordinate system would need them rotated, which is not done.
void GcodeInterpreter::refuse_rotated_curve(const SourceLocation& at, const char* name) const {
  double r = coords_.rotation_deg(coords_.system());
  if (r != 0.0)
    throw ProgramError(at, fmt::format("{} in a rotated coordinate system (G10 L2 R{}) is not supported", name, r));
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
  refuse_rotated_curve(at, "G6.2");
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
    set_program_position(nurbs_.last_point());
    pending_.push_back(MotionBlock{nurbs_.take(), started, curve_modal_});
    modal_.motion = MotionMode::none;
  }
}

void GcodeInterpreter::begin_uniform_nurbs(const CodeWord& code) {
  SourceLocation at = block_.at(*code.word);
  refuse_rotated_curve(at, "G5.2");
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
    set_program_position(last);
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
