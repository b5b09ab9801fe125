// G40, G41/G42 (D: a tool of the table), G41.1/G42.1 (D: a diameter), and what may not happen while
// compensation is on, as LinuxCNC's interpreter has it. The geometry is CutterCompensation's.

#include <fmt/format.h>

#include <cmath>

#include "interp/GcodeInterpreter.hpp"

namespace nurbsd::interp {

void GcodeInterpreter::refuse_under_comp(const Word& word, const char* linuxcnc) const {
  throw ProgramError(block_.at(word), fmt::format("{} cannot be used while cutter radius compensation is on "
                                                  "(since line {}): turn it off with G40 first (LinuxCNC: \"{}\")",
                                                  word.text, comp_since_line_, linuxcnc));
}

void GcodeInterpreter::set_cutter_comp(const CodeWord& code) {
  const SourceLocation at = block_.at(*code.word);
  if (code.key == 400) {
    // The tool stays where compensation left it; the next move goes from there to its programmed
    // end, and must be a straight one.
    if (comp_.on()) {
      straight_after_comp_ = comp_.moved();
      comp_.turn_off(at);
      release_compensated();
    }
    comp_side_.reset();
    return;
  }
  const std::string name = g_name(code.key);
  if (modal_.plane == Plane::yz)
    throw ProgramError(at, fmt::format("{} works in the G17 (XY) and G18 (ZX) planes, not in G19 (LinuxCNC: "
                                       "\"Cutter radius compensation allowed only in XY, XZ planes\")",
                                       name));
  if (comp_side_)
    throw ProgramError(at, fmt::format("{}: cutter radius compensation is on already (since line {}): G40 first "
                                       "(LinuxCNC: \"Cannot turn cutter radius comp on when on\")",
                                       name, comp_since_line_));
  CompSide side = code.key / 10 == 41 ? CompSide::left : CompSide::right;
  const Word* d = block_.take('D', name.c_str());
  double diameter_mm = 0;
  if (code.key % 10 == 1) {
    if (!d)
      throw ProgramError(at, fmt::format("{} needs D, the tool diameter (LinuxCNC: \"{} with no D word\")", name,
                                         name));
    if (const Word* l = block_.peek('L'))
      throw ProgramError(block_.at(*l), fmt::format("{} L (a lathe tool's orientation) is not supported: this "
                                                    "interpreter drives milling machines",
                                                    name));
    diameter_mm = d->value * modal_.mm_per_unit();
  } else {
    // No D, and D0, mean the tool in the spindle (LinuxCNC's tool table index 0).
    int number = modal_.loaded_tool;
    if (d && d->value < 0)
      throw ProgramError(block_.at(*d), fmt::format("{}: D {} is negative: D names a tool of the tool table "
                                                    "(LinuxCNC: \"Negative d word tool radius index used\")",
                                                    name, d->text));
    if (d && std::abs(d->value - std::round(d->value)) > 1e-4)
      throw ProgramError(block_.at(*d), fmt::format("{}: D {} is not a whole number: D names a tool of the tool "
                                                    "table (LinuxCNC: \"{} requires D word to be a whole number\")",
                                                    name, d->text, name));
    if (d && std::round(d->value) != 0) number = static_cast<int>(std::round(d->value));
    const std::optional<Tool> tool = tools_.find(number);
    if (!tool)
      throw ProgramError(block_.at(*d), fmt::format("{}: tool {} is not in the tool table (LinuxCNC: \"Requested "
                                                    "tool {} not found in the tool table\")",
                                                    name, number, number));
    diameter_mm = tool->diameter_mm;
  }
  // A negative diameter (a path for a nominal tool, the real one smaller) offsets the other way.
  if (diameter_mm < 0) side = side == CompSide::left ? CompSide::right : CompSide::left;
  comp_side_ = side;
  comp_since_line_ = at.line;
  if (diameter_mm != 0) comp_.turn_on(side, std::abs(diameter_mm) / 2, modal_.plane, position_, modal_.inches);
}

// The codes of this line that may not run while compensation is on (as it stands after the line's
// G40/G41/G42). M62-M65 are checked where they run, before G41/G42 take effect.
void GcodeInterpreter::check_codes_under_comp() const {
  if (!comp_side_) return;
  using G = CodeGroup;
  if (const CodeWord& c = block_.code(G::non_modal)) {
    switch (c.key) {
      case 280: case 300: refuse_under_comp(*c.word, "Cannot use g28 or g30 with cutter radius comp");
      case 281: case 301: refuse_under_comp(*c.word, "Cannot set reference point with cutter compensation in effect");
      case 520: case 920: case 921: case 922: case 923:
        refuse_under_comp(*c.word, "Cannot change axis offsets with cutter radius comp");
      case 530:
        if (comp_.on()) refuse_under_comp(*c.word, "Cannot use g53 with cutter radius comp");
        break;
      default: break;
    }
  }
  if (const CodeWord& c = block_.code(G::work_offset))
    refuse_under_comp(*c.word, "Cannot change coordinate systems with cutter radius compensation on");
  if (const CodeWord& c = block_.code(G::path_control))
    refuse_under_comp(*c.word, "Cannot change control mode with cutter radius compensation on");
  if (const CodeWord& c = block_.code(G::motion)) {
    if (c.key == 52 || c.key == 62)
      refuse_under_comp(*c.word, "Cannot convert spline with cutter radius compensation");
    if (c.key >= 730 && c.key != 800)
      refuse_under_comp(*c.word, "Cannot use canned cycles with cutter compensation on");
  }
}

void GcodeInterpreter::compensated_line(const Eigen::Vector3d& target, bool rapid, const SourceLocation& at) {
  straight_after_comp_ = false;
  if (!comp_.on()) {
    move_to(target, rapid, at);
    return;
  }
  comp_.line(rapid, position_, target, at, modal_.snapshot());
  release_compensated();
  set_program_position(target);
}

bool GcodeInterpreter::compensated_arc(const Eigen::Vector3d& centre, const Eigen::Vector3d& end, int turn,
                                       const SourceLocation& at) {
  if (straight_after_comp_)
    throw ProgramError(at, "the move after G40 leaves the compensated path in a straight line: an arc cannot "
                           "(LinuxCNC: \"The move just after exiting cutter compensation mode must be straight, "
                           "not an arc\")");
  if (!comp_.on()) return false;
  comp_.arc(position_, end, centre, turn, at, modal_.snapshot());
  release_compensated();
  set_program_position(end);
  return true;
}

void GcodeInterpreter::finish_comp() {
  comp_.finish();
  release_compensated();
  if (comp_.on()) comp_.turn_off(line_at_);
  comp_side_.reset();
}

// Compensated moves go out in machine terms with the offsets in force now: an offset or tool
// length change while a move is held applies to it, as in LinuxCNC, whose queue holds only moves.
void GcodeInterpreter::release_compensated() {
  const Eigen::Vector3d shift = modal_.work_offset_mm + modal_.tool_offset_mm;
  for (CompensatedItem& item : comp_.released()) {
    if (auto* block = std::get_if<MotionBlock>(&item)) {
      pending_.push_back(std::move(*block));
      continue;
    }
    const CompensatedMove& m = std::get<CompensatedMove>(item);
    MotionModal modal = m.modal;
    modal.work_offset_mm = modal_.work_offset_mm;
    modal.tool_offset_mm = modal_.tool_offset_mm;
    const Eigen::Vector3d end = coords_.to_machine(m.end) - shift;
    MotionPayload payload;
    switch (m.kind) {
      case CompensatedMove::Kind::rapid: payload = RapidMove{end}; break;
      case CompensatedMove::Kind::feed: payload = LinearMove{end}; break;
      case CompensatedMove::Kind::arc: {
        ArcMove arc;
        arc.start = coords_.to_machine(m.start) - shift;
        arc.end = end;
        arc.centre = coords_.to_machine(m.centre) - shift;
        arc.normal = coords_.to_machine_direction(Eigen::Vector3d::Unit(axes_of(m.modal.plane).normal));
        arc.direction = m.turn > 0 ? ArcDirection::counter_clockwise : ArcDirection::clockwise;
        arc.extra_turns = std::abs(m.turn) - 1;
        payload = arc;
        break;
      }
    }
    pending_.push_back(MotionBlock{std::move(payload), m.at, modal});
  }
  comp_.released().clear();
}

}  // namespace nurbsd::interp
