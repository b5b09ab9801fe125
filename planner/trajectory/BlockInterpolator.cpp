#include "planner/trajectory/BlockInterpolator.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace nurbsd::planner {

BlockInterpolator::BlockInterpolator(const ArcLengthTable& table, const VelocityProfile& profile,
                                     const Options& options)
    : table_(&table),
      profile_(&profile),
      predictor_(table, options.predictor),
      cycle_(options.cycle_s),
      t_(options.start_time_s) {
  if (!(cycle_ > 0.0) || !std::isfinite(cycle_)) throw std::invalid_argument("BlockInterpolator: cycle must be > 0 s");
  if (!(options.start_time_s >= 0.0) || !std::isfinite(options.start_time_s))
    throw std::invalid_argument("BlockInterpolator: start_time_s must be >= 0");
  if (std::abs(profile.length() - table.length()) > 1e-9 * std::max(1.0, table.length()))
    throw std::invalid_argument(fmt::format("BlockInterpolator: profile length {} mm differs from the curve's {} mm",
                                            profile.length(), table.length()));
}

Setpoint BlockInterpolator::next() {
  const Curve& curve = table_->curve();
  Setpoint sp;
  if (!done_) {
    t_ += cycle_;
    ++cycles_;
    done_ = t_ >= profile_->duration();
  }
  sp.t = t_;
  sp.last = done_;
  sp.path = profile_->at(t_);
  if (done_) {
    sp.path.s = table_->length();
    sp.u = curve.u_end();
  } else {
    sp.u = predictor_.next(sp.path.s).u;
  }
  const CurveDerivatives d = curve.derivatives(sp.u, 1);
  sp.point = d.point;
  sp.tangent = d.d1.normalized();
  return sp;
}

}  // namespace nurbsd::planner
