#include "ChordErrorMeter.hpp"

#include <algorithm>

namespace nurbsd::plan {

namespace {

double distance_to_chord(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double f = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + f * ab - p).norm();
}

}  // namespace

double ChordErrorMeter::add(const planner::PathSetpoint& sp) {
  double error = 0.0;
  if (have_previous_ && sp.curve) {
    const bool same = sp.segment == segment_;
    const double u0 = same ? u_ : sp.curve->u_begin();
    constexpr int samples = 8;
    for (int i = same ? 1 : 0; i < samples; ++i) {
      const double u = u0 + (sp.u - u0) * i / samples;
      error = std::max(error, distance_to_chord(sp.curve->point(u), point_, sp.machine));
    }
  }
  have_previous_ = true;
  segment_ = sp.segment;
  u_ = sp.u;
  point_ = sp.machine;
  max_ = std::max(max_, error);
  return error;
}

}  // namespace nurbsd::plan
