#include "interp/NurbsCurveAssembler.hpp"

#include <fmt/format.h>

#include "interp/ProgramError.hpp"

namespace nurbsd::interp {

void NurbsCurveAssembler::begin(int order, const SourceLocation& code) {
  curve_ = NurbsMove{};
  curve_.order = order;
  curve_.dialect = NurbsDialect::fanuc_g06_2;
  active_ = true;
  end_knots_ = 0;
  run_ = 0;
  started_at_ = code;
}

void NurbsCurveAssembler::add_control_point(const Eigen::Vector3d& point, double weight,
                                            const SourceLocation& weight_at, double knot,
                                            const SourceLocation& knot_at) {
  if (!(weight > 0))
    throw ProgramError(weight_at, fmt::format("NURBS weight R{} must be greater than 0", weight));
  add_knot(knot, knot_at);
  curve_.control_points.push_back(point);
  curve_.weights.push_back(weight);
}

bool NurbsCurveAssembler::add_end_knot(double knot, const SourceLocation& knot_at) {
  int order = curve_.order;
  int points = static_cast<int>(curve_.control_points.size());
  if (end_knots_ == 0) {
    if (points < order)
      throw ProgramError(knot_at, fmt::format("a NURBS curve of order {} needs at least {} control "
                                              "points before its end knots; it has {}",
                                              order, order, points));
    if (knot == curve_.knots.back() && points > order)
      throw ProgramError(knot_at, fmt::format("end knot K{} equals the last control point's knot: "
                                              "the end knot would repeat more than {} (the order) "
                                              "times",
                                              knot, order));
    if (knot <= curve_.knots.front())
      throw ProgramError(knot_at, fmt::format("end knot K{} must be greater than the start knot "
                                              "K{}",
                                              knot, curve_.knots.front()));
  } else if (knot != curve_.knots.back()) {
    throw ProgramError(knot_at, fmt::format("the last {} knots must be equal (clamped end): K{} "
                                            "differs from K{}",
                                            order, knot, curve_.knots.back()));
  }
  add_knot(knot, knot_at);
  return ++end_knots_ == order;
}

void NurbsCurveAssembler::add_knot(double knot, const SourceLocation& knot_at) {
  std::vector<double>& knots = curve_.knots;
  int order = curve_.order;
  int index = static_cast<int>(knots.size());
  if (index > 0 && knot < knots.back())
    throw ProgramError(knot_at, fmt::format("knot K{} is smaller than the knot before it (K{}): "
                                            "knots never decrease",
                                            knot, knots.back()));
  if (index > 0 && index < order && knot != knots.front())
    throw ProgramError(knot_at, fmt::format("the first {} knots must be equal (clamped start): K{} "
                                            "differs from K{}",
                                            order, knot, knots.front()));
  run_ = index > 0 && knot == knots.back() ? run_ + 1 : 1;
  if (end_knots_ == 0 && index >= order) {
    if (knot == knots.front())
      throw ProgramError(knot_at, fmt::format("start knot K{} repeats more than {} (the order) "
                                              "times",
                                              knot, order));
    if (run_ > order - 1)
      throw ProgramError(knot_at, fmt::format("interior knot K{} repeats {} times: at most the "
                                              "degree ({}) is allowed",
                                              knot, run_, order - 1));
  }
  knots.push_back(knot);
}

NurbsMove NurbsCurveAssembler::take() {
  active_ = false;
  return std::move(curve_);
}

}  // namespace nurbsd::interp
