// GcodeInterpreter: the drilling cycles G73 G81 G82 G83 G85 G89 as LinuxCNC runs them, in any
// plane: the hole positions lie in the plane, the drill goes along its normal. Every move is
// made in program coordinates and in exact stop, as LinuxCNC does.

#include <fmt/format.h>

#include <cmath>

#include "interp/ArcCentre.hpp"
#include "interp/GcodeInterpreter.hpp"

namespace nurbsd::interp {

namespace {

constexpr const char* axis_letters = "XYZ";
constexpr double peck_clearance_mm = 0.254;  // LinuxCNC's G73/G83 rapid delta: 0.010 inch
// Heights closer than this are one: the position comes back from machine coordinates with rounding,
// and a zero-length move to R is no move.
constexpr double same_height_mm = 1e-9;

}  // namespace

void GcodeInterpreter::execute_cycle(const SourceLocation& at) {
  CycleState& cycle = modal_.cycle;
  const std::string name = g_name(cycle.code);
  const PlaneAxes axes = axes_of(modal_.plane);
  const char drill_letter = axis_letters[axes.normal];
  const double unit = modal_.mm_per_unit();
  require_feed(at, name.c_str());

  // R and the depth stay from the cycle's earlier blocks (as written: in G91 they are increments again).
  if (const Word* r = block_.take('R', name.c_str())) {
    cycle.r = r->value * unit;
    cycle.has_r = true;
  }
  if (const Word* z = block_.take(drill_letter, name.c_str())) {
    cycle.depth = z->value * unit;
    cycle.has_depth = true;
  }
  if (!cycle.has_r) throw ProgramError(at, fmt::format("{} needs R, the retract plane", name));
  if (!cycle.has_depth) throw ProgramError(at, fmt::format("{} needs {}, the depth of the hole", name, drill_letter));
  double clearance = peck_clearance_mm;
  if (cycle.code == 730 || cycle.code == 830) {
    // P: how far above the last peck the drill comes back (LinuxCNC 2.9).
    if (const Word* p = block_.take('P', name.c_str())) {
      if (p->value < 0) throw ProgramError(block_.at(*p), fmt::format("peck clearance {} is negative", p->text));
      clearance = p->value * unit;
    }
    if (const Word* q = block_.take('Q', name.c_str())) {
      if (!(q->value > 0)) throw ProgramError(block_.at(*q), fmt::format("{} peck depth {} must be above 0", name, q->text));
      cycle.q = q->value * unit;
    }
    if (!cycle.q) throw ProgramError(at, fmt::format("{} needs Q, the peck depth", name));
  }
  if (cycle.code == 820 || cycle.code == 890) {
    if (const Word* p = block_.take('P', name.c_str())) {
      if (p->value < 0) throw ProgramError(block_.at(*p), fmt::format("dwell time {} is negative", p->text));
      cycle.dwell_s = p->value;
    }
  }
  int repeats = 1;
  if (const Word* l = block_.take('L', name.c_str())) repeats = integer_word(*l, 1, 100000, "number of repeats L");

  const Eigen::Vector3d start = position_;
  // The height a G98 cycle returns to: where the drill stood when this run of cycle blocks began
  // (LinuxCNC's initial level), not where the previous hole left it.
  if (!cycle.initial_level) cycle.initial_level = start[axes.normal];
  double old_cc = *cycle.initial_level;
  double r = cycle.r;
  double bottom = cycle.depth;
  double a = start[axes.first], b = start[axes.second];
  double da = 0, db = 0;
  const Word* wa = block_.take(axis_letters[axes.first], name.c_str());
  const Word* wb = block_.take(axis_letters[axes.second], name.c_str());
  if (modal_.absolute) {
    if (wa) a = wa->value * unit;
    if (wb) b = wb->value * unit;
  } else {
    // G91: R from where the drill is, the depth from R, each repeat one X Y step further.
    r += old_cc;
    bottom += r;
    da = wa ? wa->value * unit : 0.0;
    db = wb ? wb->value * unit : 0.0;
  }
  if (r < bottom)
    throw ProgramError(at, fmt::format("{}: R ({:.4f}) is below the depth {} ({:.4f}): the drill would go up", name,
                                       r / unit, drill_letter, bottom / unit));

  const PathMode path_mode = modal_.path_mode;
  modal_.path_mode = PathMode::exact_stop;
  auto point = [&](double pa, double pb, double cc) {
    Eigen::Vector3d p;
    p[axes.first] = pa;
    p[axes.second] = pb;
    p[axes.normal] = cc;
    return p;
  };
  auto traverse = [&](double cc) { move_to(point(a, b, cc), true, at); };
  auto feed = [&](double cc) { move_to(point(a, b, cc), false, at); };

  if (old_cc < r - same_height_mm) {
    move_to(point(start[axes.first], start[axes.second], r), true, at);
    old_cc = r;
  }
  const double clear_cc = modal_.retract_to_r ? r : old_cc;
  for (int n = 0; n < repeats; ++n) {
    a += da;
    b += db;
    traverse(old_cc);
    if (std::abs(old_cc - r) > same_height_mm) traverse(r);
    switch (cycle.code) {
      case 730:  // chip break: back by the clearance after every peck
      case 830:  // peck: out to R after every peck, back in to the clearance above the last depth
        for (double depth = r - *cycle.q; depth > bottom; depth -= *cycle.q) {
          feed(depth);
          if (cycle.code == 830) traverse(r);
          traverse(depth + clearance);
        }
        feed(bottom);
        traverse(clear_cc);
        break;
      case 810:
        feed(bottom);
        traverse(clear_cc);
        break;
      case 820:
        feed(bottom);
        emit(Dwell{cycle.dwell_s}, at);
        traverse(clear_cc);
        break;
      case 850:  // out at the feed to R, then to the clearance
        feed(bottom);
        feed(r);
        traverse(clear_cc);
        break;
      case 890:  // out at the feed all the way
        feed(bottom);
        emit(Dwell{cycle.dwell_s}, at);
        feed(clear_cc);
        break;
      default: break;
    }
    old_cc = clear_cc;
  }
  modal_.path_mode = path_mode;
}

}  // namespace nurbsd::interp
