#include "interp/CutterCompensation.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "interp/ProgramError.hpp"

namespace nurbsd::interp {

namespace {

constexpr double pi = std::numbers::pi;
constexpr double half_pi = pi / 2;
// LinuxCNC's angle below which a corner counts as tangent (TOLERANCE_CONCAVE_CORNER), rad.
constexpr double corner_tolerance = 0.05;

double angle_of(const Eigen::Vector2d& v) { return std::atan2(v.y(), v.x()); }
Eigen::Vector2d unit_at(double angle) { return {std::cos(angle), std::sin(angle)}; }

// The signed sweep from a to b about centre, turn as in CompensatedMove (LinuxCNC's find_turn).
double sweep_of(const Eigen::Vector2d& a, const Eigen::Vector2d& centre, int turn, const Eigen::Vector2d& b) {
  if (turn == 0) return 0;
  double from = angle_of(a - centre);
  double to = angle_of(b - centre);
  if (turn > 0) {
    if (to <= from) to += 2 * pi;
    return to - from + (turn - 1) * 2 * pi;
  }
  if (from <= to) from += 2 * pi;
  return to - from + (turn + 1) * 2 * pi;
}

// The refusal: what happened here, and the sentence LinuxCNC's interpreter gives for it.
[[noreturn]] void refuse(const SourceLocation& at, const char* what, const char* linuxcnc) {
  throw ProgramError(at, fmt::format("cutter compensation: {} (LinuxCNC: \"{}\")", what, linuxcnc));
}

}  // namespace

void CutterCompensation::turn_on(CompSide side, double radius_mm, Plane plane, const Eigen::Vector3d& tool,
                                 bool inches) {
  on_ = true;
  first_move_ = true;
  side_ = side;
  radius_ = radius_mm;
  axes_ = axes_of(plane);
  tool_ = tool;
  released_end_ = tool;
  endpoint_valid_ = false;
  // LinuxCNC compares sweeps (rad) with a length tolerance in program units: kept as it is.
  gouge_sweep_tolerance_ = inches ? 0.001 : 0.0254;
}

void CutterCompensation::turn_off(const SourceLocation& at) {
  if (on_ && !first_move_) move_endpoint_and_release(flat(tool_), at);
  release_all();
  on_ = false;
  first_move_ = true;
}

void CutterCompensation::finish() { release_all(); }

Eigen::Vector3d CutterCompensation::lift(const Eigen::Vector2d& p, double h) const {
  Eigen::Vector3d out;
  out[axes_.first] = p.x();
  out[axes_.second] = p.y();
  out[axes_.normal] = h;
  return out;
}

const CompensatedMove* CutterCompensation::front_move() const {
  for (const Held& h : queue_)
    if (const auto* m = std::get_if<CompensatedMove>(&h.item)) return m;
  return nullptr;
}

void CutterCompensation::check_room(const SourceLocation& at) const {
  if (queue_.size() >= max_held)
    throw ProgramError(at, fmt::format("cutter compensation holds the last move in the plane until the next one "
                                       "shows its corner: more than {} blocks came between two of them",
                                       max_held));
}

void CutterCompensation::hold(MotionBlock block) {
  check_room(block.source);
  queue_.push_back(Held{std::move(block)});
}

void CutterCompensation::enqueue(CompensatedMove move, const Eigen::Vector2d& direction, double sweep) {
  check_room(move.at);
  tool_ = move.end;
  queue_.push_back(Held{std::move(move), direction, sweep});
}

void CutterCompensation::release_all() {
  for (Held& h : queue_) {
    if (auto* m = std::get_if<CompensatedMove>(&h.item)) {
      m->start = released_end_;
      released_end_ = m->end;
    }
    released_.push_back(std::move(h.item));
  }
  queue_.clear();
  endpoint_valid_ = false;
}

// A concave corner: the held moves end at p instead. A held move that would have to run backwards
// (or an arc that would sweep further than programmed) to get there is a gouge.
void CutterCompensation::move_endpoint_and_release(const Eigen::Vector2d& p, const SourceLocation& at) {
  for (Held& h : queue_) {
    auto* m = std::get_if<CompensatedMove>(&h.item);
    if (!m) continue;
    if (m->kind == CompensatedMove::Kind::arc) {
      const Eigen::Vector2d c = flat(m->centre);
      const double moved = sweep_of(endpoint_, c, m->turn, p);
      if (h.sweep != 0.0 && endpoint_valid_ && std::abs(moved) > std::abs(h.sweep) + gouge_sweep_tolerance_)
        refuse(at, "the tool cannot reach this concave corner without cutting into the previous arc",
               "Arc move in concave corner cannot be reached by the tool without gouging");
    } else if (endpoint_valid_ && h.direction.dot(p - endpoint_) < 0) {
      if (m->kind == CompensatedMove::Kind::rapid)
        refuse(at, "the tool cannot reach this concave corner without running the previous rapid move backwards",
               "Straight traverse in concave corner cannot be reached by the tool without gouging");
      refuse(at, "the tool cannot reach this concave corner without running the previous straight move backwards",
             "Straight feed in concave corner cannot be reached by the tool without gouging");
    }
    m->end = lift(p, height(m->end));
  }
  release_all();
  set_endpoint(p);
}

void CutterCompensation::line(bool rapid, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                              const SourceLocation& at, const MotionModal& modal) {
  if (first_move_) {
    first_line(rapid, to, at, modal);
    return;
  }
  const CompensatedMove::Kind kind = rapid ? CompensatedMove::Kind::rapid : CompensatedMove::Kind::feed;
  const Eigen::Vector2d c = flat(tool_), o = flat(from), p = flat(to);
  if (p == o) {  // no motion in the plane: the tool moves along the normal where it stands
    enqueue(CompensatedMove{kind, {}, lift(c, height(to)), {}, 1, at, modal});
    return;
  }
  double theta = angle_of(c - o);  // from the programmed corner to the tool: the last move's normal
  double alpha = angle_of(p - o);  // this move's direction
  double beta, gamma;
  if (side_ == CompSide::left) {
    if (theta < alpha) theta += 2 * pi;
    beta = theta - alpha - half_pi;
    gamma = half_pi;
  } else {
    if (alpha < theta) alpha += 2 * pi;
    beta = alpha - theta - half_pi;
    gamma = -half_pi;
  }
  const Eigen::Vector2d end = p + radius_ * unit_at(alpha + gamma);
  const Eigen::Vector2d mid = o + radius_ * unit_at(alpha + gamma);
  const CompensatedMove* front = front_move();
  const bool front_arc = front && front->kind == CompensatedMove::Kind::arc;
  // Over the top of a tangent arc turning away from the tool (an "h"): stay on the outside.
  const bool h_shape = beta > pi - corner_tolerance && front_arc &&
                       ((side_ == CompSide::right && front->turn > 0) || (side_ == CompSide::left && front->turn < 0));
  const bool concave = beta < -corner_tolerance || beta > pi + corner_tolerance || h_shape;
  if (!concave && beta > corner_tolerance) {
    // Convex: around the corner on an arc about it (a rapid goes straight: there is no arc traverse).
    move_endpoint_and_release(c, at);
    if (rapid)
      enqueue(CompensatedMove{kind, {}, lift(mid, height(tool_)), {}, 1, at, modal});
    else
      corner_arc(o, mid, at, modal);
    release_all();
    set_endpoint(mid);
  } else if (concave && !front_arc) {
    // Line after line: back along the last move until the offsets meet.
    const double half_corner = (beta + pi) / 2;
    if (half_corner == 0.0)
      refuse(at, "a zero-degree inside corner", "Zero degree inside corner is invalid for cutter compensation");
    const double retreat = radius_ / std::tan(half_corner);
    move_endpoint_and_release(c + retreat * unit_at(theta + gamma), at);
  } else if (concave) {
    // Line after an arc: where this line's offset meets the arc's.
    const Eigen::Vector2d pc = flat(front->centre);
    const double old_radius = (pc - flat(front->end)).norm();
    const bool inside = (side_ == CompSide::left) == (front->turn > 0);
    const double normal = front->turn > 0 ? alpha + half_pi : alpha - half_pi;
    const double programmed_radius = inside ? old_radius + radius_ : old_radius - radius_;
    const double d = programmed_radius * std::cos(normal - angle_of(pc - o));
    const double l = (inside ? d - radius_ : d + radius_) / old_radius;
    if (l > 1.0 || l < -1.0)
      refuse(at, "the tool does not fit in the corner between the previous arc and this line",
             "Arc to straight motion makes a corner the compensated tool can't fit in without gouging");
    const double sign = (inside == (front->turn > 0)) ? -1.0 : 1.0;
    move_endpoint_and_release(pc + old_radius * unit_at(sign * std::acos(l) + normal + pi), at);
  } else {
    release_all();  // tangent: straight on
    set_endpoint(c);
  }
  enqueue(CompensatedMove{kind, {}, lift(end, height(to)), {}, 1, at, modal}, p - o);
}

void CutterCompensation::first_line(bool rapid, const Eigen::Vector3d& to, const SourceLocation& at,
                                    const MotionModal& modal) {
  const Eigen::Vector2d c = flat(tool_), p = flat(to);
  if ((p - c).norm() <= radius_)
    refuse(at, fmt::format("the entry move is {:.4f} mm long in the plane, not longer than the tool radius {:.4f} mm",
                           (p - c).norm(), radius_).c_str(),
           "Length of cutter compensation entry move is not greater than the tool radius");
  // The tool ends beside the programmed end, square to the entry move.
  const double alpha = angle_of(p - c) + (side_ == CompSide::left ? half_pi : -half_pi);
  set_endpoint(c);
  enqueue(CompensatedMove{rapid ? CompensatedMove::Kind::rapid : CompensatedMove::Kind::feed, {},
                          lift(p + radius_ * unit_at(alpha), height(to)), {}, 1, at, modal},
          unit_at(alpha));
  first_move_ = false;
}

void CutterCompensation::arc(const Eigen::Vector3d& from, const Eigen::Vector3d& to, const Eigen::Vector3d& centre,
                             int turn, const SourceLocation& at, const MotionModal& modal) {
  const bool inside = (side_ == CompSide::left) == (turn > 0);  // the tool on the centre's side
  if (first_move_) {
    first_arc(to, centre, turn, at, modal);
    return;
  }
  const Eigen::Vector2d c = flat(tool_), o = flat(from), e = flat(to), pc = flat(centre);
  const double arc_radius = (pc - e).norm();
  double theta = angle_of(c - o) + (side_ == CompSide::left ? -half_pi : half_pi);  // last move's direction
  double delta = angle_of(pc - o);
  const double alpha = turn > 0 ? delta - half_pi : delta + half_pi;  // this arc's direction at its start
  double beta = side_ == CompSide::left ? theta - alpha : alpha - theta;
  if (beta > 1.5 * pi) beta -= 2 * pi;
  else if (beta < -half_pi) beta += 2 * pi;
  double gamma;
  if (inside) {
    gamma = angle_of(pc - e);
    if (arc_radius <= radius_)
      refuse(at, fmt::format("the arc's radius {:.4f} mm is not larger than the tool radius {:.4f} mm on its inside",
                             arc_radius, radius_).c_str(),
             "Tool radius not less than arc radius with comp");
  } else {
    gamma = angle_of(e - pc);
    delta += pi;
  }
  const Eigen::Vector2d end = e + radius_ * unit_at(gamma);
  const bool concave = beta < -corner_tolerance || beta > pi + corner_tolerance ||
                       (std::abs(beta - pi) < corner_tolerance && !inside);
  const CompensatedMove* front = front_move();
  if (concave && !(front && front->kind == CompensatedMove::Kind::arc)) {
    // Arc after a line: where the line's offset meets this arc's.
    const double across = arc_radius * std::sin(beta - half_pi);
    const double reach = inside ? arc_radius - radius_ : arc_radius + radius_;
    const double l = (inside ? across + radius_ : across - radius_) / reach;
    if (l > 1.0 || l < -1.0)
      refuse(at, "the tool cannot reach the corner between the previous line and this arc",
             "Arc move in concave corner cannot be reached by the tool without gouging");
    double angle;
    if (inside)
      angle = turn > 0 ? theta + std::asin(l) : theta - std::asin(l);
    else
      angle = turn > 0 ? theta + pi - std::asin(l) : theta + pi + std::asin(l);
    move_endpoint_and_release(pc + reach * unit_at(angle), at);
  } else if (concave) {
    // Arc after an arc: where the two offset circles meet.
    const Eigen::Vector2d prev_centre = flat(front->centre);
    const double old_radius = (prev_centre - flat(front->end)).norm();
    const double new_radius = inside ? arc_radius - radius_ : arc_radius + radius_;
    const double between = (prev_centre - pc).norm();
    if (old_radius == 0 || between == 0)
      refuse(at, "this arc has the centre of the previous one",
             "Arc to arc motion is invalid because the arcs have the same center");
    const double a = (old_radius * old_radius + between * between - new_radius * new_radius) / (2 * old_radius * between);
    if (a > 1.0 || a < -1.0)
      refuse(at, "the tool does not fit in the corner between the previous arc and this one",
             "Arc to arc motion makes a corner the compensated tool can't fit in without gouging");
    const double pullback = std::acos(a);
    const bool prev_inside = (side_ == CompSide::left) == (front->turn > 0);
    const double sign = (prev_inside == (turn > 0)) ? 1.0 : -1.0;
    move_endpoint_and_release(prev_centre + old_radius * unit_at(angle_of(pc - prev_centre) + sign * pullback), at);
  } else if (beta > corner_tolerance) {
    // Convex: around the corner first.
    const Eigen::Vector2d mid = o + radius_ * unit_at(delta);
    release_all();
    corner_arc(o, mid, at, modal);
    release_all();
    set_endpoint(mid);
  } else {
    release_all();  // tangent
    set_endpoint(c);
  }
  enqueue(CompensatedMove{CompensatedMove::Kind::arc, {}, lift(end, height(to)), lift(pc, height(tool_)), turn, at,
                          modal},
          {}, sweep_of(o, pc, turn, e));
}

void CutterCompensation::first_arc(const Eigen::Vector3d& to, const Eigen::Vector3d& centre, int turn,
                                   const SourceLocation& at, const MotionModal& modal) {
  const bool inside = (side_ == CompSide::left) == (turn > 0);
  const Eigen::Vector2d c = flat(tool_), e = flat(to), pc = flat(centre);
  if ((e - c).norm() <= radius_)
    refuse(at, "the entry arc's chord is not longer than the tool radius",
           "Radius of cutter compensation entry arc is not greater than the tool radius");
  if (inside && (pc - c).norm() <= radius_)
    refuse(at, "the entry arc's radius is not larger than the tool radius on its inside",
           "Tool radius not less than arc radius with comp");
  const double gamma = inside ? angle_of(pc - e) : angle_of(e - pc);
  const Eigen::Vector2d end = e + radius_ * unit_at(gamma);
  // The compensated arc runs from the tool to the offset end, its centre on the line from that end
  // through the programmed centre.
  const double half_chord = (c - end).norm() / 2;
  const double towards_centre = angle_of(pc - end);
  const double corner = angle_of(c - end) - towards_centre;
  if (std::abs(std::cos(corner)) < 1e-6)
    refuse(at, "no arc through the tool's position fits the entry arc's offset",
           "Tool radius not less than arc radius with comp");
  const Eigen::Vector2d new_centre = end + half_chord / std::cos(corner) * unit_at(towards_centre);
  first_move_ = false;
  enqueue(CompensatedMove{CompensatedMove::Kind::arc, {}, lift(end, height(to)), lift(new_centre, height(tool_)),
                          turn, at, modal},
          {}, sweep_of(c, new_centre, turn, end));
}

void CutterCompensation::corner_arc(const Eigen::Vector2d& corner, const Eigen::Vector2d& to,
                                    const SourceLocation& at, const MotionModal& modal) {
  // Sweep 0: its end is never moved.
  enqueue(CompensatedMove{CompensatedMove::Kind::arc, {}, lift(to, height(tool_)), lift(corner, height(tool_)),
                          side_ == CompSide::left ? -1 : 1, at, modal});
}

}  // namespace nurbsd::interp
