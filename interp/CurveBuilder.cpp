#include "interp/CurveBuilder.hpp"

#include <exception>
#include <type_traits>

#include <fmt/format.h>

#include "interp/ArcCentre.hpp"
#include "interp/ProgramError.hpp"
#include "planner/geometry/CircularArc.hpp"
#include "planner/geometry/Line.hpp"
#include "planner/geometry/Nurbs.hpp"

namespace nurbsd::interp {

std::unique_ptr<const planner::Curve> CurveBuilder::make_curve(const MotionBlock& block,
                                                                 const Eigen::Vector3d& offset) const {
  return std::visit(
      [&](const auto& move) -> std::unique_ptr<const planner::Curve> {
        using T = std::decay_t<decltype(move)>;
        if constexpr (std::is_same_v<T, RapidMove> || std::is_same_v<T, LinearMove>) {
          const Eigen::Vector3d end = move.end + offset;
          if ((end - position_).norm() < min_length_mm) return nullptr;
          return std::make_unique<planner::Line>(position_, end);
        } else if constexpr (std::is_same_v<T, ArcMove>) {
          // Start from where the machine is: the interpreter's start equals it up to rounding.
          return std::make_unique<planner::CircularArc>(
              position_, move.end + offset, move.centre + offset, move.normal,
              move.direction,
              // The interpreter has checked the radii as LinuxCNC does; accept what it accepted.
              move.extra_turns, 100.0 * arc_tolerances(block.modal.program_in_inches).spiral_abs_mm);
        } else if constexpr (std::is_same_v<T, NurbsMove>) {
          std::vector<Eigen::Vector3d> points;
          points.reserve(move.control_points.size());
          for (const Eigen::Vector3d& p : move.control_points) points.push_back(p + offset);
          return std::make_unique<planner::Nurbs>(move.order - 1, std::move(points), move.weights, move.knots);
        } else {
          return nullptr;
        }
      },
      block.payload);
}

std::optional<BuiltCurve> CurveBuilder::build(const MotionBlock& block) {
  try {
    std::unique_ptr<const planner::Curve> curve = make_curve(block, machine_offset(block.modal));
    if (!curve) return std::nullopt;
    auto table = std::make_unique<const planner::ArcLengthTable>(*curve);
    if (!(table->length() >= min_length_mm)) return std::nullopt;
    position_ = curve->point(curve->u_end());
    return BuiltCurve{std::move(curve), std::move(table)};
  } catch (const ProgramError&) {
    throw;
  } catch (const std::exception& e) {
    throw ProgramError(block.source, fmt::format("the planner cannot use this move: {}", e.what()));
  }
}

}  // namespace nurbsd::interp
