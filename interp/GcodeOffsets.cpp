// GcodeInterpreter: tool length offsets, coordinate systems, G10, G28/G30 homes and G92/G52.

#include <fmt/format.h>

#include <cmath>

#include "interp/GcodeInterpreter.hpp"

namespace nurbsd::interp {

namespace {

constexpr const char* axis_letters = "XYZ";

int system_of(int work_offset_code) { return work_offset_code <= 59 ? work_offset_code - 53 : work_offset_code - 584; }

}  // namespace

bool GcodeInterpreter::execute_non_modal(const CodeWord& code) {
  switch (code.key) {
    case 100: set_with_g10(code); return true;
    case 280: case 300: go_home(code); return true;
    case 281: case 301: store_home(code); return false;
    case 520: case 920: case 921: case 922: case 923: set_axis_offset(code); return true;
    default: return false;  // G4 and G53 are done elsewhere
  }
}

void GcodeInterpreter::set_tool_length(const CodeWord& code) {
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  if (code.key == 430) {
    const Word* h = block_.take('H', "G43");
    int tool = h ? integer_word(*h, 0, 99999, "tool number") : modal_.loaded_tool;
    std::optional<Tool> found = tools_.find(tool);
    if (!found)
      throw ProgramError(block_.at(h ? *h : *code.word),
                         fmt::format("tool {} is not in the machine's tool table", tool));
    offset = found->offset_mm;
    modal_.length_offset_tool = tool;
  } else if (code.key == 431) {
    // G43.1 Z: a length given in the program (LinuxCNC's dynamic tool length offset).
    const Word* z = block_.take('Z', "G43.1");
    if (!z) throw ProgramError(block_.at(*code.word), "G43.1 needs Z, the tool length offset");
    offset.z() = z->value * modal_.mm_per_unit();
    modal_.length_offset_tool = 0;
  } else {
    modal_.length_offset_tool = 0;
  }
  // The machine does not move: the same machine position has new program coordinates.
  coords_.set_tool_offset(offset);
  offsets_changed();
}

void GcodeInterpreter::set_work_offset(const CodeWord& code) {
  const int work_offset_code = code.key % 10 == 0 ? code.key / 10 : code.key;
  const int system = system_of(work_offset_code);
  if (!system_defined_[static_cast<std::size_t>(system)])
    throw ProgramError(block_.at(*code.word), fmt::format("work offset {} is not defined in the machine file, nor set "
                                                          "by G10 L2 or L20",
                                                          code.word->text));
  modal_.work_offset_code = work_offset_code;
  coords_.select(system);
  offsets_changed();
}

void GcodeInterpreter::set_with_g10(const CodeWord& code) {
  SourceLocation at = block_.at(*code.word);
  const Word* l = block_.take('L', "G10");
  if (!l) throw ProgramError(at, "G10 needs L: L1, L10 or L11 (tool table), L2 or L20 (coordinate system)");
  int kind = integer_word(*l, 0, 100, "G10 L");
  if (kind == 1 || kind == 10 || kind == 11)
    set_tool_with_g10(kind, at);
  else if (kind == 2 || kind == 20)
    set_origin_with_g10(kind, at);
  else
    throw ProgramError(block_.at(*l), fmt::format("G10 {} does not exist: expected L1, L2, L10, L11 or L20", l->text));
}

// G10 L1: the tool's offsets (X Y Z, Z its length) and radius R as given. L10: the offsets that
// make the current position read the given coordinates with this tool's offset applied; L11 the
// same in G59.3 without G92/G52.
void GcodeInterpreter::set_tool_with_g10(int l, const SourceLocation& at) {
  const Word* p = block_.take('P', "G10");
  if (!p) throw ProgramError(at, fmt::format("G10 L{} needs P, the tool number", l));
  int number = integer_word(*p, 1, 99999, "tool number");
  Tool tool = tools_.find(number).value_or(Tool{});
  const double unit = modal_.mm_per_unit();
  if (const Word* r = block_.take('R', "G10")) tool.diameter_mm = 2.0 * r->value * unit;
  // The program position this tool's table entry gives (not the offset G43 applied), with the
  // named axes replaced; the new offsets make it the current position. Under an XY rotation a
  // single named axis moves both X and Y offsets, as in LinuxCNC.
  const int system = l == 11 ? parameter::systems : coords_.system();
  const Eigen::Vector3d axis = l == 10 ? coords_.axis_offset() : Eigen::Vector3d::Zero();
  const Eigen::Vector3d origin = coords_.origin(system);
  Eigen::Vector3d wanted = coords_.to_program_direction_in(system, machine_ - origin - tool.offset_mm) - axis;
  bool any = false;
  for (int i = 0; i < 3; ++i)
    if (const Word* w = block_.take(axis_letters[i], "G10")) {
      if (l == 1)
        tool.offset_mm[i] = w->value * unit;
      else
        wanted[i] = w->value * unit;
      any = true;
    }
  if (any && l != 1) tool.offset_mm = machine_ - origin - coords_.to_machine_direction_in(system, wanted + axis);
  tools_.set(number, tool);
  if (number == modal_.loaded_tool) loaded_tool_changed();
}

// G10 L2: system P's origin (and XY rotation R) as given, in machine coordinates. L20: the origin
// that makes the current position read the given coordinates in system P.
void GcodeInterpreter::set_origin_with_g10(int l, const SourceLocation& at) {
  const Word* p = block_.take('P', "G10");
  if (!p) throw ProgramError(at, fmt::format("G10 L{} needs P, the coordinate system (1 = G54 .. 9 = G59.3, 0 = the "
                                             "current one)",
                                             l));
  int system = integer_word(*p, 0, parameter::systems, "coordinate system P");
  if (system == 0) system = coords_.system();
  const double unit = modal_.mm_per_unit();
  const Word* r = block_.take('R', "G10");
  if (r) coords_.set_rotation(system, r->value);
  Eigen::Vector3d origin = coords_.origin(system);
  if (l == 2) {
    for (int i = 0; i < 3; ++i)
      if (const Word* w = block_.take(axis_letters[i], "G10")) origin[i] = w->value * unit;
  } else {
    // The program position in system P now, with the named axes replaced by the given values.
    Eigen::Vector3d wanted = coords_.to_program_in(system, machine_);
    bool any = false;
    for (int i = 0; i < 3; ++i)
      if (const Word* w = block_.take(axis_letters[i], "G10")) {
        wanted[i] = w->value * unit;
        any = true;
      }
    if (any)
      origin = machine_ - coords_.tool_offset() - coords_.to_machine_direction_in(system, wanted + coords_.axis_offset());
  }
  coords_.set_origin(system, origin);
  system_defined_[static_cast<std::size_t>(system)] = true;
  offsets_changed();
}

// G28/G30: a rapid to the intermediate point the axis words give (if any), then a rapid of those
// axes (all, without axis words) to the stored home, in machine coordinates.
void GcodeInterpreter::go_home(const CodeWord& code) {
  SourceLocation at = block_.at(*code.word);
  const char* name = code.key == 280 ? "G28" : "G30";
  const int stored = code.key == 280 ? parameter::g28_home : parameter::g30_home;
  bool axis[3] = {block_.peek('X') != nullptr, block_.peek('Y') != nullptr, block_.peek('Z') != nullptr};
  bool any = axis[0] || axis[1] || axis[2];
  if (any) move_to(target_from(position_, name), true, at);
  Eigen::Vector3d home = machine_;
  for (int i = 0; i < 3; ++i)
    if (!any || axis[i]) home[i] = parameters_.get(stored + i) * settings_.parameter_unit_mm;
  move_to_machine(home, true, at);
}

void GcodeInterpreter::store_home(const CodeWord& code) {
  const int stored = code.key == 281 ? parameter::g28_home : parameter::g30_home;
  for (int i = 0; i < 3; ++i) parameters_.set(stored + i, machine_[i] / settings_.parameter_unit_mm);
}

// G92: the offset that makes the current position read the given coordinates. G92.1 clears it,
// G92.2 suspends it, G92.3 restores it from its parameters. G52: the offset as given.
void GcodeInterpreter::set_axis_offset(const CodeWord& code) {
  const double unit = modal_.mm_per_unit();
  const char* name = code.key == 520 ? "G52" : "G92";
  switch (code.key) {
    case 921: coords_.set_axis_offset(Eigen::Vector3d::Zero(), false); break;
    case 922: coords_.set_axis_offset(coords_.stored_axis_offset(), false); break;
    case 923: coords_.set_axis_offset(coords_.stored_axis_offset(), true); break;
    default: {
      if (!block_.has_axis())
        throw ProgramError(block_.at(*code.word), fmt::format("{} needs axis words: the coordinates to set", name));
      Eigen::Vector3d offset = coords_.axis_offset();
      const Eigen::Vector3d unshifted = position_ + offset;  // the program position without any axis offset
      for (int i = 0; i < 3; ++i)
        if (const Word* w = block_.take(axis_letters[i], name)) {
          double v = w->value * unit;
          offset[i] = code.key == 520 ? v : unshifted[i] - v;
        }
      coords_.set_axis_offset(offset, true);
      break;
    }
  }
  offsets_changed();
}

}  // namespace nurbsd::interp
