#include "planner/orientation/TangentOrientation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace nurbsd::planner {

namespace {

struct UnitWithRate {
  Eigen::Vector3d value;
  Eigen::Vector3d rate;  // per mm of path
};

// v / |v| and its derivative from v and dv.
UnitWithRate normalise(const Eigen::Vector3d& v, const Eigen::Vector3d& dv) {
  const double m = v.norm();
  const Eigen::Vector3d e = v / m;
  return {e, (dv - e * e.dot(dv)) / m};
}

UnitWithRate tangent(const CurveDerivatives& d) {
  const double speed = d.d1.norm();
  return normalise(d.d1, d.d2 / speed);
}

UnitWithRate reference_z(const TangentReference& ref, const CurveDerivatives& d, const UnitWithRate& t) {
  if (ref.kind == TangentReference::Kind::binormal)
    return normalise(d.d1.cross(d.d2), d.d1.cross(d.d3) / d.d1.norm());
  const Eigen::Vector3d& n = ref.normal;
  return normalise(n - n.dot(t.value) * t.value, -n.dot(t.rate) * t.value - n.dot(t.value) * t.rate);
}

double wrap(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

}  // namespace

TangentOrientation::TangentOrientation(const Eigen::Quaterniond& start, const Eigen::Quaterniond& target,
                                       double path_length_mm, const TangentReference& reference,
                                       const CurveDerivatives& begin, const CurveDerivatives& end)
    : reference_(reference), path_length_(path_length_mm) {
  if (reference_.kind == TangentReference::Kind::surface_normal) reference_.normal.normalize();
  for (const CurveDerivatives* d : {&begin, &end}) {
    const Eigen::Vector3d t = d->d1.normalized();
    const bool degenerate = reference_.kind == TangentReference::Kind::binormal
                                ? d->d1.cross(d->d2).norm() <= 1e-12 * d->d1.squaredNorm()
                                : t.cross(reference_.normal).norm() <= 1e-9;
    if (degenerate)
      throw std::invalid_argument(reference_.kind == TangentReference::Kind::binormal
                                      ? "X_TANGENT_POSE: the curve is straight at an end, its binormal is undefined"
                                      : "X_TANGENT_POSE: the path tangent is parallel to the surface normal");
  }
  roll_start_ = roll_of(start, begin);
  roll_change_ = wrap(roll_of(target, end) - roll_start_);
}

Eigen::Matrix3d TangentOrientation::frame(const CurveDerivatives& d) const {
  const UnitWithRate t = tangent(d);
  const Eigen::Vector3d z = reference_z(reference_, d, t).value;
  Eigen::Matrix3d f;
  f << t.value, z.cross(t.value), z;
  return f;
}

double TangentOrientation::roll_of(const Eigen::Quaterniond& q, const CurveDerivatives& d) const {
  const Eigen::Matrix3d f = frame(d);
  const Eigen::Vector3d z = q.normalized() * Eigen::Vector3d::UnitZ();
  // Rot(x, phi) carries e_z to (0, -sin phi, cos phi).
  return std::atan2(-z.dot(f.col(1)), z.dot(f.col(2)));
}

Eigen::Quaterniond TangentOrientation::orientation(double s, const CurveDerivatives& d) const {
  const double roll = roll_start_ + roll_change_ * std::clamp(s, 0.0, 1.0);
  return Eigen::Quaterniond(frame(d) * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()).toRotationMatrix());
}

double TangentOrientation::angular_rate(double, const CurveDerivatives& d) const {
  const UnitWithRate x = tangent(d);
  const UnitWithRate z = reference_z(reference_, d, x);
  const UnitWithRate y{z.value.cross(x.value), z.rate.cross(x.value) + z.value.cross(x.rate)};
  const Eigen::Vector3d omega_frame =
      0.5 * (x.value.cross(x.rate) + y.value.cross(y.rate) + z.value.cross(z.rate));
  return (omega_frame + roll_change_ / path_length_ * x.value).norm();
}

}  // namespace nurbsd::planner
