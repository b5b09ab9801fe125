#pragma once
// Time-bounded u(s) for the real-time path (paper, "Parameter prediction" and "Correction"):
// predict u for the next path length by extrapolating the last three or four (s, u) pairs (quadratic
// eq. 10, cubic eq. 12), or, in the first steps of each smooth span and whenever the steps are longer
// than the table's intervals there, from a cubic through the table's nodes;
// measure the predicted point's length with the table and a 3-point rule, and correct once with the
// first-order (eq. 18) or second-order (eq. 21) model of s(u). A fixed number of operations per step,
// no allocation, no iteration to convergence.

#include <array>
#include <cstddef>
#include <vector>

#include "planner/arclength/ArcLengthTable.hpp"

namespace nurbsd::planner {

enum class CorrectionOrder { first, second };

struct ParameterStep {
  double u = 0.0;                       // corrected parameter
  double u_predicted = 0.0;             // before the correction
  double predicted_length_error = 0.0;  // s - s(u_predicted), mm: what the correction removed
};

class ParameterPredictor {
 public:
  struct Options {
    int extrapolation_points = 4;  // 3: quadratic (eq. 10), 4: cubic (eq. 12)
    CorrectionOrder correction = CorrectionOrder::second;
  };

  // Keeps a reference to table. Throws std::invalid_argument for extrapolation_points not 3 or 4.
  explicit ParameterPredictor(const ArcLengthTable& table) : ParameterPredictor(table, Options{}) {}
  ParameterPredictor(const ArcLengthTable& table, const Options& options);
  explicit ParameterPredictor(const ArcLengthTable&& table) = delete;  // would dangle
  ParameterPredictor(const ArcLengthTable&& table, const Options& options) = delete;

  // Forget the history: the next step starts again from the table.
  void reset() { count_ = 0; }
  // u for path length s (clamped to [0, length]). Meant for non-decreasing s; a step back resets.
  ParameterStep next(double s);

 private:
  double predict_from_table(double s, std::size_t interval) const;
  void remember(double s, double u);

  const ArcLengthTable* table_;
  Options options_;
  std::vector<std::size_t> span_first_;  // first interval of each span
  std::vector<std::size_t> span_last_;   // last interval of each span
  std::array<double, 4> s_{};            // history, oldest first
  std::array<double, 4> u_{};
  int count_ = 0;
  int span_ = -1;
};

}  // namespace nurbsd::planner
