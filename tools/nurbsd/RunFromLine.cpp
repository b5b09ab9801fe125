#include "tools/nurbsd/RunFromLine.hpp"

#include <cmath>
#include <sstream>
#include <vector>

#include <fmt/format.h>

#include "interp/GcodeInterpreter.hpp"
#include "interp/ProgramSource.hpp"
#include "interp/krl/KukaFrame.hpp"
#include "kinematics/GantryXyz.hpp"
#include "tools/nurbsd/MdiSession.hpp"
#include "tools/machine-file/ProgramTrajectory.hpp"

namespace nurbsd::daemon {

namespace {

RunFromLine refuse(std::string why) {
  RunFromLine r;
  r.error = std::move(why);
  return r;
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// Where the last move before the prefix's end leaves the tool (machine coordinates), and the feed.
struct PrefixEnd {
  std::optional<Eigen::Vector3d> point;
  double feed_mm_s = 0.0;
};

PrefixEnd interpret_prefix(const std::string& prefix, const std::string& name, const interp::InterpreterSettings& settings) {
  std::istringstream in(prefix);
  interp::GcodeInterpreter interpreter(in, name, settings);
  PrefixEnd end;
  while (const auto block = interpreter.next_block()) {
    const interp::MotionModal& m = block->modal;
    std::optional<Eigen::Vector3d> p;
    if (const auto* r = std::get_if<interp::RapidMove>(&block->payload)) p = r->end;
    else if (const auto* l = std::get_if<interp::LinearMove>(&block->payload)) p = l->end;
    else if (const auto* a = std::get_if<interp::ArcMove>(&block->payload)) p = a->end;
    else if (const auto* n = std::get_if<interp::NurbsMove>(&block->payload)) p = n->control_points.back();
    if (p) end.point = *p + m.work_offset_mm + m.tool_offset_mm;
    end.feed_mm_s = m.feed_mm_s;
  }
  return end;
}

// A machine point in G54 as the approach's interpreter reads it: the machine file's G54 and what the
// parameter file kept over it (G10 L2 P1 with its rotation, G92), so the approach ends where it aims.
Eigen::Vector3d in_g54(const Eigen::Vector3d& machine_point, const machine::MachineFile& machine) {
  return machine::ProgramTrajectory::interpreter_at(machine, machine_point).start_mm;
}

}  // namespace

void restore_tool_change(RunFromLine& r, int line, int tool) {
  std::vector<std::string> program = split_lines(r.program.text), approach = split_lines(r.approach.text);
  if (line < 2 || int(program.size()) < line - 1 || approach.empty()) return;
  program[std::size_t(line - 2)] = fmt::format("M61 Q{} {}", tool, program[std::size_t(line - 2)]);
  approach.insert(approach.begin() + 1, fmt::format("T{} M6", tool));
  const auto join = [](const std::vector<std::string>& lines) {
    std::string out;
    for (const std::string& l : lines) out += l + "\n";
    return out;
  };
  r.program.text = join(program);
  r.approach.text = join(approach);
  r.approach_summary = fmt::format("the change to tool {} (the lines before load it: resume once it is in the spindle), "
                                   "then {}", tool, r.approach_summary);
}

RunFromLine run_from_line(const ProgramText& program, int line, const machine::MachineFile& machine,
                          const Eigen::Vector3d& started_at) {
  if (interp::program_kind(program.name) != interp::ProgramKind::gcode)
    return refuse("start at a line: this is G-code's; a KRL program's is run_from_krl_line");
  const std::vector<std::string> lines = split_lines(program.text);
  if (line < 2 || line > int(lines.size()))
    return refuse(fmt::format("start at line {}: '{}' has lines 1 to {} (line 1 is a plain start)", line, program.name,
                              lines.size()));
  std::string prefix;
  MdiSession modal(false);
  for (int i = 0; i < line - 1; ++i) {
    prefix += lines[std::size_t(i)] + "\n";
    modal.accept(lines[std::size_t(i)]);
  }
  // Mid-contour under G41/G42 the tool's place depends on the moves before and after: started there,
  // the first move would be a new entry move and cut a different path.
  if (modal.cutter_comp_on())
    return refuse(fmt::format("start at line {}: cutter radius compensation (G41/G42) is on there: start at a line "
                              "before it is turned on or after its G40",
                              line));
  PrefixEnd end;
  try {
    end = interpret_prefix(prefix, program.name, machine::ProgramTrajectory::interpreter_at(machine, started_at));
  } catch (const std::exception& e) {
    return refuse(e.what());
  }
  if (!end.point) return refuse(fmt::format("start at line {}: no move before it, so it starts where a plain start does", line));

  RunFromLine r;
  r.point = *end.point;
  // The program: every line keeps its number; the modal state stands on the line before N.
  std::string text;
  for (int i = 0; i < line - 2; ++i) text += "\n";
  text += modal.modal_text() + "\n";
  for (std::size_t i = std::size_t(line - 1); i < lines.size(); ++i) text += lines[i] + "\n";
  r.program = {program.name, program.file, std::move(text)};

  const Eigen::Vector3d& p = r.point;
  if (const auto* g = dynamic_cast<const kinematics::GantryXyz*>(machine.kinematics.kinematics.get())) {
    // The top of Z's soft travel, over every Z motor.
    double top = INFINITY;
    for (std::size_t j = 0; j < g->motors().size(); ++j) {
      const auto& m = g->motors()[j];
      if (m.axis != 2) continue;
      const machine::SoftLimit s = machine.soft_limits.of(j, *g);
      top = std::min(top, std::max(m.sign * s.min + m.offset, m.sign * s.max + m.offset));
    }
    const double feed = end.feed_mm_s > 0 ? end.feed_mm_s : machine.limits.max_feed_mm_s / 4;
    const Eigen::Vector3d above = in_g54({p.x(), p.y(), top}, machine), at = in_g54(p, machine);
    r.approach = {"approach", {}, fmt::format("G21 G90 G17 G54 G49 G61\nG0 Z{:.9f}\nG0 X{:.9f} Y{:.9f}\nG1 Z{:.9f} F{:.9f}\nM2\n",
                                              above.z(), above.x(), above.y(), at.z(), feed * 60.0)};
    r.approach_summary = fmt::format("up to Z {:.3f}, across to X {:.3f} Y {:.3f}, down to Z {:.3f} at {:.1f} mm/s", top,
                                     p.x(), p.y(), p.z(), feed);
  } else {
    const Eigen::Matrix3d kuka = machine.kinematics.tool_orientation.toRotationMatrix() *
                                 Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
    const Eigen::Vector3d abc = interp::krl::abc_deg_of(kuka);
    r.approach = {"approach.src", {}, fmt::format("DEF approach()\nPTP {{X {:.9f}, Y {:.9f}, Z {:.9f}, A {:.9f}, B {:.9f}, "
                                                  "C {:.9f}}}\nEND\n",
                                                  p.x(), p.y(), p.z(), abc.x(), abc.y(), abc.z())};
    r.approach_summary = fmt::format("PTP to ({:.3f}, {:.3f}, {:.3f}) mm", p.x(), p.y(), p.z());
  }
  return r;
}

}  // namespace nurbsd::daemon
