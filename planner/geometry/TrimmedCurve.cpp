#include "planner/geometry/TrimmedCurve.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace nurbsd::planner {

TrimmedCurve::TrimmedCurve(std::shared_ptr<const Curve> base, double u0, double u1) : u0_(u0), u1_(u1) {
  if (!base) throw std::invalid_argument("TrimmedCurve: no base curve");
  if (const auto* trimmed = dynamic_cast<const TrimmedCurve*>(base.get())) base = trimmed->base();
  base_ = std::move(base);
  if (!std::isfinite(u0) || !std::isfinite(u1)) throw std::invalid_argument("TrimmedCurve: bounds must be finite");
  if (u0 < base_->u_begin() || u1 > base_->u_end())
    throw std::invalid_argument(fmt::format("TrimmedCurve: [{}, {}] leaves the base curve's range [{}, {}]", u0, u1,
                                            base_->u_begin(), base_->u_end()));
  if (!(u0 < u1)) throw std::invalid_argument(fmt::format("TrimmedCurve: empty range [{}, {}]", u0, u1));
  const std::vector<double> breaks = base_->breakpoints();
  const bool at_break = u1 < base_->u_end() && std::find(breaks.begin(), breaks.end(), u1) != breaks.end();
  u1_inside_ = at_break ? std::max(u0, std::nextafter(u1, u0)) : u1;
}

CurveDerivatives TrimmedCurve::derivatives(double u, int order) const {
  return base_->derivatives(u >= u1_ ? u1_inside_ : std::max(u, u0_), order);
}

std::vector<double> TrimmedCurve::breakpoints() const {
  std::vector<double> result{u0_};
  for (double b : base_->breakpoints())
    if (b > u0_ && b < u1_) result.push_back(b);
  result.push_back(u1_);
  return result;
}

}  // namespace nurbsd::planner
