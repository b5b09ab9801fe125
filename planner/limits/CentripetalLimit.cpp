#include "planner/limits/CentripetalLimit.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace nurbsd::planner {

namespace {
constexpr double infinity = std::numeric_limits<double>::infinity();
}  // namespace

CentripetalLimit::CentripetalLimit(double max_accel_mm_s2) : max_accel_(max_accel_mm_s2) {
  if (!(max_accel_mm_s2 > 0.0) || !std::isfinite(max_accel_mm_s2))
    throw std::invalid_argument("CentripetalLimit: acceleration must be > 0 mm/s^2");
}

double CentripetalLimit::max_speed(double k) const { return k > 0.0 ? std::sqrt(max_accel_ / k) : infinity; }

double CentripetalLimit::max_curvature(double v) const { return v > 0.0 ? max_accel_ / (v * v) : infinity; }

}  // namespace nurbsd::planner
