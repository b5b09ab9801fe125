#include "planner/orientation/TrimmedOrientation.hpp"

#include <stdexcept>

#include <fmt/format.h>

namespace nurbsd::planner {

TrimmedOrientation::TrimmedOrientation(std::shared_ptr<const RotationalInterpolation> base, double f0, double f1)
    : base_(std::move(base)), f0_(f0), f1_(f1) {
  if (!base_) throw std::invalid_argument("TrimmedOrientation: no base orientation");
  if (!(f0 >= 0.0 && f0 < f1 && f1 <= 1.0))
    throw std::invalid_argument(fmt::format("TrimmedOrientation: need 0 <= f0 ({}) < f1 ({}) <= 1", f0, f1));
}

}  // namespace nurbsd::planner
