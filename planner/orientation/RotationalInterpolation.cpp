#include "planner/orientation/RotationalInterpolation.hpp"

#include <stdexcept>

#include "planner/orientation/FixedOrientation.hpp"
#include "planner/orientation/ScrewOrientation.hpp"
#include "planner/orientation/TangentOrientation.hpp"
#include "planner/orientation/ZAxisOrientation.hpp"

namespace nurbsd::planner {

const char* to_string(OrientationMode mode) {
  switch (mode) {
    case OrientationMode::fixed_orient: return "FIXED_ORIENT";
    case OrientationMode::z_pose: return "Z_POSE";
    case OrientationMode::z_pose_no_spin: return "Z_POSE_NO_SPIN";
    case OrientationMode::full_pose: return "FULL_POSE";
    case OrientationMode::x_tangent_pose: return "X_TANGENT_POSE";
  }
  return "?";
}

std::unique_ptr<RotationalInterpolation> make_rotational_interpolation(const RotationalInterpolationInput& in,
                                                                       const Curve& curve) {
  if (in.mode == OrientationMode::fixed_orient) return std::make_unique<FixedOrientation>(in.start);
  if (!(in.path_length_mm > 0.0))
    throw std::invalid_argument(std::string(to_string(in.mode)) +
                                ": the path length must be > 0 mm (a turn on the spot has no path to follow)");
  switch (in.mode) {
    case OrientationMode::z_pose:
      return std::make_unique<ZAxisOrientation>(in.start, in.target, in.path_length_mm, true);
    case OrientationMode::z_pose_no_spin:
      return std::make_unique<ZAxisOrientation>(in.start, in.target, in.path_length_mm, false);
    case OrientationMode::full_pose:
      return std::make_unique<ScrewOrientation>(in.start, in.target, in.path_length_mm);
    case OrientationMode::x_tangent_pose:
      return std::make_unique<TangentOrientation>(in.start, in.target, in.path_length_mm, in.reference,
                                                  curve.derivatives(curve.u_begin()),
                                                  curve.derivatives(curve.u_end()));
    case OrientationMode::fixed_orient: break;
  }
  return std::make_unique<FixedOrientation>(in.start);
}

}  // namespace nurbsd::planner
