#pragma once
// The tool orientation along one motion as a function of the path fraction s = l / L, apart from
// the path itself (like KDL's RotationalInterpolation beside its Path). Orientations are unit
// quaternions in the same frame as the curve's points.
//
// angular_rate() is |omega| per mm of path: the orientation speed is angular_rate * path speed, so an
// orientation speed limit W bounds the path speed by W / angular_rate at that point.

#include <Eigen/Geometry>
#include <memory>

#include "planner/geometry/Curve.hpp"
#include "planner/orientation/OrientationMode.hpp"

namespace nurbsd::planner {

class RotationalInterpolation {
 public:
  virtual ~RotationalInterpolation() = default;

  // s in [0, 1] (clamped). d: the curve's derivatives at the parameter where the path fraction is s;
  // only XTangentPose reads it (order 2, order 3 with a binormal reference). Allocates nothing.
  virtual Eigen::Quaterniond orientation(double s, const CurveDerivatives& d) const = 0;
  // rad per mm of path at the same point.
  virtual double angular_rate(double s, const CurveDerivatives& d) const = 0;
};

// What Z stays normal to under XTangentPose.
struct TangentReference {
  enum class Kind {
    surface_normal,  // a plane's normal (its projection perpendicular to the tangent)
    binormal,       // the curve's binormal: Z normal to its osculating (tangent, principal normal) plane
  };
  Kind kind = Kind::surface_normal;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // SurfaceNormal only
};

struct RotationalInterpolationInput {
  OrientationMode mode = OrientationMode::fixed_orient;
  Eigen::Quaterniond start = Eigen::Quaterniond::Identity();
  Eigen::Quaterniond target = Eigen::Quaterniond::Identity();
  double path_length_mm = 0.0;  // L
  TangentReference reference;   // XTangentPose only
};

// Throws std::invalid_argument for a path length that is not > 0 when the orientation must move
// along it (a turn on the spot needs its own time parametrisation), and for an XTangentPose curve
// whose tangent is parallel to the surface normal at either end.
std::unique_ptr<RotationalInterpolation> make_rotational_interpolation(const RotationalInterpolationInput& in,
                                                                       const Curve& curve);

}  // namespace nurbsd::planner
