#pragma once
// u(s) to machine precision by safeguarded Newton iteration on the table's reference length: the yardstick
// the predictor-corrector is measured against. Iterates to convergence, so not for the real-time path.

#include "planner/arclength/ArcLengthTable.hpp"

namespace nurbsd::planner {

class ExactParameterSolver {
 public:
  explicit ExactParameterSolver(const ArcLengthTable& table) : table_(&table) {}
  explicit ExactParameterSolver(const ArcLengthTable&& table) = delete;  // would dangle
  double solve(double s) const;  // s clamped to [0, length]

 private:
  const ArcLengthTable* table_;
};

}  // namespace nurbsd::planner
