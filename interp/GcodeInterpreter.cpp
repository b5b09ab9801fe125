#include "interp/GcodeInterpreter.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "interp/ArcCentre.hpp"
#include "interp/CommentCommand.hpp"

namespace nurbsd::interp {

namespace {

constexpr std::size_t max_line_length = 65536;
constexpr const char* axis_letters = "XYZ";
constexpr const char* offset_letters = "IJK";

int system_of(int work_offset_code) { return work_offset_code <= 59 ? work_offset_code - 53 : work_offset_code - 584; }

// Selects coordinate system 1..9 (G54..G59.3) as a G5x word does; the caller then moves the program
// coordinates (offsets_changed).
void select_system(WorkCoordinates& coords, ModalState& modal, int system) {
  coords.select(system);
  modal.work_offset_code = system <= 6 ? 53 + system : 584 + system;
}

}  // namespace

GcodeInterpreter::GcodeInterpreter(std::istream& program, std::string file_name, InterpreterSettings settings)
    : in_(program),
      settings_(std::move(settings)),
      files_(in_, std::move(file_name)),
      flow_(files_, parameters_, settings_.limits, settings_.subroutine_path),
      coords_(parameters_, settings_.parameter_unit_mm),
      tools_(settings_.tools) {
  line_at_.file = files_.file_name();
  // The machine file's offsets and homes, then what the parameter file kept from the last job.
  for (const auto& [code, origin] : settings_.work_offsets) {
    coords_.set_origin(system_of(code), origin);
    system_defined_[static_cast<std::size_t>(system_of(code))] = true;
  }
  for (int i = 0; i < 3; ++i) {
    parameters_.set(parameter::g28_home + i, settings_.g28_home_mm[i] / settings_.parameter_unit_mm);
    parameters_.set(parameter::g30_home + i, settings_.g30_home_mm[i] / settings_.parameter_unit_mm);
  }
  for (const auto& [index, value] : settings_.parameters) {
    if (!ParameterTable::valid(index)) continue;
    parameters_.set(index, value);
    const int system = (index - parameter::first_system) / 20 + 1;
    if (index >= parameter::first_system && system <= parameter::systems)
      system_defined_[static_cast<std::size_t>(system)] = true;
  }
  // The system #5220 selects (a G55 of MDI, or of a job that ended without M2/M30), as LinuxCNC's
  // init starts in it; out of 1..9, or without an origin: G54.
  const int kept = static_cast<int>(parameters_.get(parameter::system_number) + 0.0001);
  const int system = kept >= 1 && kept <= parameter::systems && system_defined_[static_cast<std::size_t>(kept)] ? kept : 1;
  coords_.select(1);  // start_mm is in G54
  parameters_.set_named("_VALUE", 0.0);
  parameters_.set_named("_VALUE_RETURNED", 0.0);
  offsets_changed();
  set_program_position(settings_.start_mm);
  select_system(coords_, modal_, system);
  offsets_changed();
}

std::map<int, double> GcodeInterpreter::persistent_parameters() const {
  // LinuxCNC's var file: the G28 and G30 homes, G92, the selected system and the nine systems.
  static constexpr std::pair<int, int> kept_ranges[] = {{5161, 5166}, {5181, 5186}, {5210, 5216}, {5220, 5390}};
  std::map<int, double> kept;
  for (const auto& [first, last] : kept_ranges)
    for (int i = first; i <= last; ++i) kept[i] = parameters_.get(i);
  return kept;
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
  if (!files_.next(line_)) {
    if (!files_.in_program()) flow_.end_of_file(line_at_);
    return false;
  }
  if (line_at_.file != files_.file_name()) line_at_.file = files_.file_name();  // into or out of a subroutine file
  line_at_.line = files_.line();
  line_at_.column = 1;
  if (line_.size() > max_line_length)
    throw ProgramError(line_at_, fmt::format("line is longer than {} characters", max_line_length));
  if (flow_.skipping()) {
    lexer_.lex(line_, line_at_, parameters_, settings_.block_delete, lexed_, LineLexer::Mode::ControlOnly);
    SourceLocation at = line_at_;
    if (lexed_.oword) at.column = lexed_.oword->column;
    // Only an O-word that ends the skip and must run (elseif, else, a loop's end) goes on.
    if (!flow_.skip(lexed_, lexer_.saw_m99(), at)) return true;
  }
  lexer_.lex(line_, line_at_, parameters_, settings_.block_delete, lexed_);
  execute_line();
  return true;
}

void GcodeInterpreter::check_end_of_program() {
  finish_comp();
  if (nurbs_.active())
    throw ProgramError(nurbs_.started_at(),
                       fmt::format("the program ends inside this G6.2 curve: it needs {} knot-only "
                                   "K blocks to end, {} given",
                                   nurbs_.order(), nurbs_.end_knots()));
  if (uniform_nurbs_.active())
    throw ProgramError(uniform_nurbs_.started_at(),
                       "the program ends inside this G5.2 spline: expected G5.3 to end it");
  flow_.end_of_stream(line_at_);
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
  if (lexed_.block_deleted) return;
  parameters_.set_named("_LINE", line_at_.line);
  execute_comments();
  if (lexed_.empty()) return;
  seen_content_ = true;
  if (lexed_.oword) {
    SourceLocation at = line_at_;
    at.column = lexed_.oword->column;
    if (nurbs_.active() || uniform_nurbs_.active())
      throw ProgramError(at, "an O-word inside a NURBS curve: end the curve first");
    // O1000 or O<name> alone before anything else names the main program (Fanuc).
    bool program_name = lexed_.oword->keyword == OwordKeyword::program_number && !executed_;
    executed_ = true;
    if (!program_name) flow_.execute(*lexed_.oword, at);
    return;
  }
  executed_ = true;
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
  for (const ParameterAssignment& a : lexed_.assignments) {
    if (a.target.name.empty())
      parameters_.set(a.target.index, a.value);
    else
      parameters_.set_named(a.target.name, a.value);
  }
}

void GcodeInterpreter::execute_comments() {
  for (const Comment& c : lexed_.comments) {
    CommentCommand command = read_comment(c.text);
    SourceLocation at = line_at_;
    at.column = c.column;
    switch (command.kind) {
      case CommentKind::plain:
      case CommentKind::print: break;  // PRINT goes to the controller's log, not the operator
      case CommentKind::message: emit(OperatorMessage{command.text, false}, at); break;
      case CommentKind::debug: emit(OperatorMessage{with_parameter_values(command.text, parameters_), true}, at); break;
      case CommentKind::abort_program:
        throw ProgramError(at, fmt::format("the program aborts: {}", with_parameter_values(command.text, parameters_)));
    }
  }
}

int GcodeInterpreter::integer_word(const Word& w, int min, int max, const char* what) const {
  if (!(w.value >= min && w.value <= max) || w.value != std::floor(w.value))
    throw ProgramError(block_.at(w),
                       fmt::format("{}: {} is out of range, expected an integer from {} to {}", what,
                                   w.text, min, max));
  return static_cast<int>(w.value);
}

void GcodeInterpreter::emit(MotionPayload payload, const SourceLocation& at) {
  MotionBlock block{std::move(payload), at, modal_.snapshot()};
  if (comp_.holding())
    comp_.hold(std::move(block));  // behind the compensated move it follows
  else
    pending_.push_back(std::move(block));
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

// #5400 and #5401.. #5410: the tool in the spindle and its table entry, as LinuxCNC shows them.
void GcodeInterpreter::loaded_tool_changed() {
  const Tool tool = tools_.find(modal_.loaded_tool).value_or(Tool{});
  parameters_.set(parameter::tool_number, modal_.loaded_tool);
  for (int i = 0; i < 3; ++i) parameters_.set(parameter::tool_offset + i, tool.offset_mm[i] / settings_.parameter_unit_mm);
  parameters_.set(parameter::tool_diameter, tool.diameter_mm / settings_.parameter_unit_mm);
}

void GcodeInterpreter::set_machine(const Eigen::Vector3d& machine) {
  machine_ = machine;
  position_ = coords_.to_program(machine);
  const double unit = modal_.mm_per_unit();
  for (int i = 0; i < 3; ++i) {
    parameters_.set(parameter::position + i, position_[i] / unit);
    parameters_.set(5021 + i, machine_[i] / unit);  // LinuxCNC's absolute position, #<_abs_x> ...
  }
}

// An offset, the rotation or the units changed: the machine stays, its program coordinates move.
void GcodeInterpreter::offsets_changed() {
  modal_.work_offset_mm = coords_.translation();
  modal_.tool_offset_mm = coords_.tool_offset();
  set_machine(machine_);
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

void GcodeInterpreter::move_to_machine(const Eigen::Vector3d& machine_target, bool rapid, const SourceLocation& at) {
  const Eigen::Vector3d end = machine_target - modal_.work_offset_mm - modal_.tool_offset_mm;
  if (rapid)
    emit(RapidMove{end}, at);
  else
    emit(LinearMove{end}, at);
  set_machine(machine_target);
}

void GcodeInterpreter::move_to(const Eigen::Vector3d& program_target, bool rapid, const SourceLocation& at) {
  move_to_machine(coords_.to_machine(program_target), rapid, at);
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
  if (const CodeWord& c = block_.code(G::tool_change); c && c.key == 61) {
    // LinuxCNC's M61 Q: says which tool is in the spindle; nothing is changed, nothing stops.
    const Word* q = block_.take('Q', "M61");
    if (!q) throw ProgramError(block_.at(*c.word), "M61 needs Q, the number of the tool in the spindle");
    modal_.loaded_tool = integer_word(*q, 0, 99999, "tool number");
    loaded_tool_changed();
    emit_event(EventKind::tool_set, modal_.loaded_tool, *c.word);
  } else if (c) {
    modal_.loaded_tool = modal_.selected_tool;
    loaded_tool_changed();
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
  if (const CodeWord& c = block_.code(G::plane)) {
    const Plane plane = c.key == 170 ? Plane::xy : c.key == 180 ? Plane::zx : Plane::yz;
    if (comp_side_ && plane != modal_.plane)
      refuse_under_comp(*c.word, "Cannot change planes with cutter radius compensation on");
    modal_.plane = plane;
  }
  if (const CodeWord& c = block_.code(G::units)) {
    modal_.inches = c.key == 200;
    offsets_changed();  // #5420.. are in program units
  }
  if (const CodeWord& c = block_.code(G::cutter_comp)) set_cutter_comp(c);
  check_codes_under_comp();
  const CodeWord& tool_length = block_.code(G::tool_length);
  if (tool_length) set_tool_length(tool_length);
  if (const CodeWord& c = block_.code(G::work_offset)) set_work_offset(c);
  if (const CodeWord& c = block_.code(G::path_control)) {
    modal_.blend_tolerance_mm.reset();
    if (c.key == 610 || c.key == 611) {  // G61 exact path, G61.1 exact stop: both stop at every corner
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
  if (const CodeWord& c = block_.code(G::retract_mode)) modal_.retract_to_r = c.key == 990;
  if (non_modal && non_modal.key == 53)
    throw ProgramError(block_.at(*non_modal.word), "G5.3 without a G5.2 spline to end");
  // G10, G28, G30, G52, G92 and G43.1 take the line's axis words: no motion goes with them.
  bool axes_taken = non_modal && execute_non_modal(non_modal);
  const CodeWord& axes_user = axes_taken ? non_modal : tool_length;
  axes_taken = axes_taken || (tool_length && tool_length.key == 431);
  const CodeWord& motion = block_.code(G::motion);
  if (axes_taken) {
    if (motion && block_.has_axis())
      throw ProgramError(block_.at(*motion.word), fmt::format("{} and {} both want this line's axis words: put them "
                                                              "on separate lines",
                                                              motion.word->text, axes_user.word->text));
    if (motion) execute_motion(motion, false);
  } else {
    execute_motion(motion, non_modal && non_modal.key == 530);
  }
  if (const CodeWord& c = block_.code(G::subprogram)) execute_subprogram(c);
  if (const CodeWord& c = block_.code(G::stop)) {
    EventKind kind = c.key == 0 || c.key == 60 ? EventKind::pause
                     : c.key == 1             ? EventKind::optional_pause
                                              : EventKind::program_end;
    if (kind == EventKind::program_end) finish_comp();  // M2/M30 end compensation (G40)
    emit_event(kind, c.key, *c.word);
    if (kind == EventKind::program_end) {
      finished_ = true;
      // M2/M30 go back to G54, as LinuxCNC's (its convert_stop): the next program starts there.
      select_system(coords_, modal_, 1);
      offsets_changed();
    }
  }
}

// M62/M63 (with the motion) and M64/M65 (at once) P: both switch the output where the program stands.
void GcodeInterpreter::set_output(const CodeWord& code) {
  static constexpr const char* names[] = {"M62", "M63", "M64", "M65"};
  const char* name = names[code.key - 62];
  if (comp_side_)
    refuse_under_comp(*code.word, code.key <= 63 ? "Cannot set motion digital output with cutter radius compensation on"
                                                 : "Cannot set auxiliary digital output with cutter radius compensation on");
  const Word* p = block_.take('P', name);
  if (!p) throw ProgramError(block_.at(*code.word), fmt::format("{} needs P, the output number", name));
  const int output = integer_word(*p, 0, 31, "output number");
  emit_event(code.key % 2 == 0 ? EventKind::output_on : EventKind::output_off, output, *p);
}

void GcodeInterpreter::execute_subprogram(const CodeWord& code) {
  SourceLocation at = block_.at(*code.word);
  if (code.key == 99) {
    flow_.fanuc_return(at);
    return;
  }
  const Word* p = block_.take('P', "M98");
  if (!p) throw ProgramError(at, "M98 needs P, the number of the subprogram to call (O<number>)");
  int number = integer_word(*p, 0, 99999999, "subprogram number");
  int repeats = 1;
  if (const Word* l = block_.take('L', "M98")) repeats = integer_word(*l, 0, 1000000, "M98 repeat count L");
  if (repeats > 0) flow_.call_fanuc(std::to_string(number), repeats, at);
}

void GcodeInterpreter::execute_motion(const CodeWord& code, bool machine_coordinates) {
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
      default: break;  // a canned cycle
    }
  }
  SourceLocation at = code ? block_.at(*code.word) : block_.at_start();
  bool new_cycle = code && code.key >= 730 && code.key != 800;
  if (new_cycle) {
    // A cycle begun afresh needs its R and depth again; the same cycle block after block keeps them.
    if (modal_.motion != MotionMode::canned_cycle || modal_.cycle.code != code.key) {
      std::optional<double> level;
      if (modal_.motion == MotionMode::canned_cycle) level = modal_.cycle.initial_level;
      modal_.cycle = CycleState{};
      modal_.cycle.code = code.key;
      modal_.cycle.initial_level = level;
    }
    modal_.motion = MotionMode::canned_cycle;
  }
  if (machine_coordinates && modal_.motion != MotionMode::rapid && modal_.motion != MotionMode::linear)
    throw ProgramError(block_.at(*block_.code(CodeGroup::non_modal).word),
                       "G53 moves in machine coordinates with G0 or G1 only");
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
      if (machine_coordinates) {
        execute_machine_move(rapid, at);
        return;
      }
      compensated_line(target_from(position_, rapid ? "G0" : "G1"), rapid, at);
      return;
    }
    case MotionMode::arc_clockwise:
    case MotionMode::arc_counter_clockwise: {
      if (!block_.has_axis() && !arc_words) return;
      bool clockwise = modal_.motion == MotionMode::arc_clockwise;
      execute_arc(clockwise, at, clockwise ? "G2" : "G3");
      return;
    }
    case MotionMode::canned_cycle:
      if (!block_.has_axis()) {
        if (new_cycle) throw ProgramError(at, fmt::format("{} needs axis words: where to drill", g_name(modal_.cycle.code)));
        return;
      }
      if (comp_side_)  // a cycle left in force from before G41/G42
        throw ProgramError(at, fmt::format("{} cannot drill while cutter radius compensation is on (since line {}): "
                                           "G40 first (LinuxCNC: \"Cannot use canned cycles with cutter compensation "
                                           "on\")",
                                           g_name(modal_.cycle.code), comp_since_line_));
      execute_cycle(at);
      return;
  }
}

// G53 G0/G1: the named axes go to machine coordinates, the others stay where they are.
void GcodeInterpreter::execute_machine_move(bool rapid, const SourceLocation& at) {
  const CodeWord& g53 = block_.code(CodeGroup::non_modal);
  if (!modal_.absolute)
    throw ProgramError(block_.at(*g53.word), "G53 takes absolute machine coordinates: it cannot be used in G91");
  Eigen::Vector3d target = machine_;
  for (int i = 0; i < 3; ++i)
    if (const Word* w = block_.take(axis_letters[i], "G53")) target[i] = w->value * modal_.mm_per_unit();
  move_to_machine(target, rapid, at);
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
  Eigen::Vector3d centre = start;
  centre[axes.first] = centre2.x();
  centre[axes.second] = centre2.y();
  if (compensated_arc(centre, end, clockwise ? -turns : turns, at)) return;
  // The arc as the machine runs it: offsets and the XY rotation applied to its points and axis.
  const Eigen::Vector3d shift = modal_.work_offset_mm + modal_.tool_offset_mm;
  const Eigen::Vector3d machine_end = coords_.to_machine(end);
  ArcMove arc;
  arc.start = machine_ - shift;
  arc.end = machine_end - shift;
  arc.centre = coords_.to_machine(centre) - shift;
  arc.normal = coords_.to_machine_direction(Eigen::Vector3d::Unit(axes.normal));
  arc.direction = clockwise ? ArcDirection::clockwise : ArcDirection::counter_clockwise;
  arc.extra_turns = turns - 1;
  emit(std::move(arc), at);
  set_machine(machine_end);
}

}  // namespace nurbsd::interp
