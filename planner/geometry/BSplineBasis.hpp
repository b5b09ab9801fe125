#pragma once
// The p + 1 non-zero B-spline basis functions N_(span-p..span),p(u) on a knot vector (Piegl &
// Tiller, The NURBS Book, A2.2), for the fitting and interpolation that set up linear systems in
// them. Fixed-size work arrays: no allocation.

#include <array>
#include <span>
#include <stdexcept>
#include <vector>

namespace nurbsd::planner {

constexpr int max_basis_degree = 5;

// n.size() == p + 1, p <= max_basis_degree; knots[span] <= u < knots[span + 1] (or u the last knot).
inline void bspline_basis(const std::vector<double>& knots, int span, double u, int p, std::span<double> n) {
  if (p < 0 || p > max_basis_degree) throw std::invalid_argument("B-spline basis: degree outside 0..5");
  std::array<double, max_basis_degree + 1> left{}, right{};
  n[0] = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[j] = u - knots[span + 1 - j];
    right[j] = knots[span + j] - u;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      const double t = n[r] / (right[r + 1] + left[j - r]);
      n[r] = saved + right[r + 1] * t;
      saved = left[j - r] * t;
    }
    n[j] = saved;
  }
}

}  // namespace nurbsd::planner
