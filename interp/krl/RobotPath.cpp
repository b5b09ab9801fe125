#include "interp/krl/RobotPath.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "planner/geometry/CircularArc.hpp"
#include "planner/geometry/InterpolatingSpline.hpp"
#include "planner/geometry/Line.hpp"
#include "planner/geometry/Nurbs.hpp"

namespace nurbsd::interp::krl {

namespace {

Eigen::Quaterniond rotation_of(const Eigen::Isometry3d& f) { return kuka_tool_z_frame(f.linear()); }

// The circle from a through b to c, or turned by angle_deg about its axis from a.
std::unique_ptr<const planner::Curve> circle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                                             std::optional<double> angle_deg, const SourceLocation& at) {
  const Eigen::Vector3d ab = b - a, ac = c - a;
  const Eigen::Vector3d n = ab.cross(ac);
  if (n.norm() <= 1e-9 * ab.norm() * ac.norm() || n.norm() == 0.0)
    throw ProgramError(at, "CIRC: the start, auxiliary and target points are in line");
  // Circumcentre (closed form).
  const Eigen::Vector3d centre =
      a + (ac.squaredNorm() * n.cross(ab) + ab.squaredNorm() * ac.cross(n)) / (2.0 * n.squaredNorm());
  Eigen::Vector3d normal = n.normalized();
  if (!angle_deg) return std::make_unique<planner::CircularArc>(a, c, centre, normal, planner::ArcDirection::counter_clockwise);
  // CA: a negative angle turns against the start-aux-target sense. CircularArc counts a start equal to
  // its end as one full turn and full_turns as the turns beyond it.
  double angle = *angle_deg * std::numbers::pi / 180.0;
  if (angle < 0) normal = -normal, angle = -angle;
  const double turn = 2 * std::numbers::pi;
  const int whole = static_cast<int>(std::floor(angle / turn));
  const double rest = angle - whole * turn;
  if (rest < 1e-12)
    return std::make_unique<planner::CircularArc>(a, a, centre, normal, planner::ArcDirection::counter_clockwise, whole - 1);
  const Eigen::Vector3d end = centre + Eigen::AngleAxisd(angle, normal) * (a - centre);
  return std::make_unique<planner::CircularArc>(a, end, centre, normal, planner::ArcDirection::counter_clockwise, whole);
}

}  // namespace

Eigen::Quaterniond kuka_tool_z_frame(const Eigen::Matrix3d& kuka_rotation) {
  return Eigen::Quaterniond(kuka_rotation * Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitY()))
      .normalized();
}

std::vector<RobotSegment> robot_segments(const RobotBlock& block, const Eigen::Isometry3d& start) {
  std::vector<RobotSegment> out;
  Eigen::Vector3d here = start.translation();
  Eigen::Quaterniond facing = rotation_of(start);
  const auto add = [&](std::unique_ptr<const planner::Curve> curve, const Eigen::Quaterniond& target,
                       const SourceLocation& at) {
    here = curve->point(curve->u_end());
    out.push_back({std::move(curve), facing, target, at});
    facing = target;
  };
  // A line to where the tool stands has no curve: the tool only turns (a turn on the spot).
  const auto add_line = [&](const Eigen::Vector3d& to, const Eigen::Quaterniond& target, const SourceLocation& at) {
    if (to == here) {
      out.push_back({nullptr, facing, target, at});
      facing = target;
      return;
    }
    add(std::make_unique<planner::Line>(here, to), target, at);
  };
  try {
    if (const auto* lin = std::get_if<LinMove>(&block.payload)) {
      add_line(lin->target.frame.translation(), rotation_of(lin->target.frame), block.source);
    } else if (const auto* circ = std::get_if<CircMove>(&block.payload)) {
      add(circle(here, circ->aux.frame.translation(), circ->target.frame.translation(), circ->angle_deg, block.source),
          rotation_of(circ->target.frame), block.source);
    } else if (const auto* nurbs = std::get_if<NurbsPoseMove>(&block.payload)) {
      add(std::make_unique<planner::Nurbs>(nurbs->degree, nurbs->control_points, nurbs->weights, nurbs->knots),
          nurbs->target_orientation ? kuka_tool_z_frame(nurbs->target_orientation->toRotationMatrix()) : facing, block.source);
    } else if (const auto* spline = std::get_if<SplineMove>(&block.payload)) {
      std::vector<Eigen::Vector3d> run;
      const SplinePoint* run_last = nullptr;
      const auto flush = [&] {
        if (!run_last) return;
        run.insert(run.begin(), here);
        try {
          add(std::make_unique<planner::Nurbs>(planner::interpolate_points(run).curve), rotation_of(run_last->target.frame),
              run_last->source);
        } catch (const std::invalid_argument& e) {
          throw ProgramError(run_last->source, std::string("SPL: ") + e.what());
        }
        run.clear();
        run_last = nullptr;
      };
      for (const SplinePoint& p : spline->points) {
        if (p.kind == SplineSegmentKind::spl) {
          run.push_back(p.target.frame.translation());
          run_last = &p;
          continue;
        }
        flush();
        if (p.kind == SplineSegmentKind::slin)
          add_line(p.target.frame.translation(), rotation_of(p.target.frame), p.source);
        else
          add(circle(here, p.aux->frame.translation(), p.target.frame.translation(), p.angle_deg, p.source),
              rotation_of(p.target.frame), p.source);
      }
      flush();
    }
  } catch (const std::invalid_argument& e) {
    throw ProgramError(block.source, e.what());
  }
  return out;
}

}  // namespace nurbsd::interp::krl
