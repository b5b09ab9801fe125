#include "interp/ArcCentre.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "interp/ProgramError.hpp"

namespace nurbsd::interp {

PlaneAxes axes_of(Plane plane) {
  switch (plane) {
    case Plane::zx: return {2, 0, 1};
    case Plane::yz: return {1, 2, 0};
    case Plane::xy: break;
  }
  return {0, 1, 2};
}

ArcTolerances arc_tolerances(bool program_in_inches) {
  constexpr double mm_per_inch = 25.4;
  if (program_in_inches)
    return {2 * 0.001 * std::numbers::sqrt2 * mm_per_inch, 0.001, 0.00005 * mm_per_inch};
  return {2 * 0.01 * std::numbers::sqrt2, 0.001, 0.00005 * mm_per_inch};
}

Eigen::Vector2d centre_from_radius(const Eigen::Vector2d& start, const Eigen::Vector2d& end,
                                   double radius, bool clockwise, const ArcTolerances& tol,
                                   const SourceLocation& where) {
  Eigen::Vector2d chord = end - start;
  double length = chord.norm();
  if (length < 1e-9)
    throw ProgramError(where, "an R arc cannot be a full circle (start and end are the same "
                              "point): give the centre with I J K");
  double half = length / 2;
  double r = std::abs(radius);
  if (r < half - tol.radius_mm)
    throw ProgramError(where, fmt::format("arc radius {:.4f} mm is too small to reach the end "
                                          "point: the end is {:.4f} mm away",
                                          r, length));
  double rise = std::sqrt(std::max(0.0, r * r - half * half));
  Eigen::Vector2d left(-chord.y() / length, chord.x() / length);
  // A counter-clockwise arc of at most half a turn has its centre left of the chord; R < 0 asks
  // for the longer arc, on the other side.
  double side = (clockwise ? -1.0 : 1.0) * (radius < 0 ? -1.0 : 1.0);
  return start + chord / 2 + side * rise * left;
}

void check_centre(const Eigen::Vector2d& start, const Eigen::Vector2d& end,
                  const Eigen::Vector2d& centre, const ArcTolerances& tol,
                  const SourceLocation& where) {
  double r_start = (start - centre).norm();
  double r_end = (end - centre).norm();
  if (r_start < tol.radius_mm || r_end < tol.radius_mm)
    throw ProgramError(where, fmt::format("zero-radius arc: the centre is {} point",
                                          r_start < tol.radius_mm ? "the start" : "the end"));
  double abs_err = std::abs(r_end - r_start);
  double rel_err = abs_err / std::max(r_start, r_end);
  // LinuxCNC: a small spiral is fine, relative to the radius, up to 100 times the absolute bound.
  if (abs_err > 100 * tol.spiral_abs_mm || (abs_err > tol.spiral_abs_mm && rel_err > tol.spiral_rel))
    throw ProgramError(where, fmt::format("radius to the end of the arc differs from the radius to "
                                          "its start: start radius {:.4f} mm, end radius {:.4f} mm "
                                          "(differ by {:.4g} mm, {:.3f}%)",
                                          r_start, r_end, abs_err, rel_err * 100));
}

}  // namespace nurbsd::interp
