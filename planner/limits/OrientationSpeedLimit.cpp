#include "planner/limits/OrientationSpeedLimit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "planner/limits/SampledMaximum.hpp"

namespace nurbsd::planner {

namespace {

double rate_at(const RotationalInterpolation& r, const ArcLengthTable& table, double u) {
  return r.angular_rate(table.length_at(u) / table.length(), table.curve().derivatives(u));
}

double golden_max(const RotationalInterpolation& r, const ArcLengthTable& table, double a, double b) {
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  double c = b - g * (b - a), d = a + g * (b - a);
  double fc = rate_at(r, table, c), fd = rate_at(r, table, d);
  for (int i = 0; i < 60 && b - a > 1e-14; ++i) {
    if (fc > fd) {
      b = d, d = c, fd = fc;
      c = b - g * (b - a), fc = rate_at(r, table, c);
    } else {
      a = c, c = d, fc = fd;
      d = a + g * (b - a), fd = rate_at(r, table, d);
    }
  }
  return std::max(fc, fd);
}

}  // namespace

double max_angular_rate(const RotationalInterpolation& orientation, const ArcLengthTable& table) {
  std::vector<double> u;
  for (const ArcLengthInterval& in : table.intervals()) {
    u.push_back(in.u0);
    u.push_back(0.5 * (in.u0 + in.u1));
  }
  u.push_back(table.intervals().back().u1);
  std::vector<double> rate(u.size());
  for (std::size_t i = 0; i < u.size(); ++i) rate[i] = rate_at(orientation, table, u[i]);
  double worst = *std::max_element(rate.begin(), rate.end());
  for (std::size_t i = 1; i + 1 < u.size(); ++i)
    if (rate[i] >= rate[i - 1] && rate[i] >= rate[i + 1] && rate[i] > 0.0)
      worst = std::max(worst, golden_max(orientation, table, u[i - 1], u[i + 1]));
  return worst;
}

double orientation_speed_limit(const RotationalInterpolation& orientation, const ArcLengthTable& table,
                               double max_rad_s) {
  if (!(max_rad_s > 0.0)) throw std::invalid_argument("orientation speed limit must be > 0 rad/s");
  const double worst = max_angular_rate(orientation, table);
  return worst > 0.0 ? max_rad_s / worst : std::numeric_limits<double>::infinity();
}

std::vector<SpeedLimitInterval> orientation_speed_limits(const RotationalInterpolation& orientation,
                                                         const ArcLengthTable& table, double max_rad_s) {
  if (!(max_rad_s > 0.0)) throw std::invalid_argument("orientation speed limit must be > 0 rad/s");
  constexpr int samples = 4;  // per interval; the intervals are already short where the curve bends
  const double s_origin = table.intervals().front().s0;
  std::vector<SpeedLimitInterval> out;
  out.reserve(table.intervals().size());
  for (const ArcLengthInterval& in : table.intervals()) {
    const double worst =
        sampled_maximum([&](double u) { return rate_at(orientation, table, u); }, in.u0, in.u1, samples).value;
    out.push_back({in.s1 - s_origin, worst > 0.0 ? max_rad_s / worst : std::numeric_limits<double>::infinity()});
  }
  out.back().s_end = table.length();
  return out;
}

}  // namespace nurbsd::planner
