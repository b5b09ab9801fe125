#pragma once
// Gauss-Legendre rules on [a, b] (paper eqs. 4-6): the 3-point rule measures short lengths in the
// real-time path, the 5-point rule is the reference the arc-length table is built and checked with.

#include <array>

namespace nurbsd::planner {

template <int N>
struct GaussLegendreRule;

template <>
struct GaussLegendreRule<3> {
  static constexpr std::array<double, 3> nodes{-0.77459666924148337704, 0.0, 0.77459666924148337704};
  static constexpr std::array<double, 3> weights{0.55555555555555555556, 0.88888888888888888889,
                                                 0.55555555555555555556};
};

template <>
struct GaussLegendreRule<5> {
  static constexpr std::array<double, 5> nodes{-0.90617984593866399280, -0.53846931010568309104, 0.0,
                                               0.53846931010568309104, 0.90617984593866399280};
  static constexpr std::array<double, 5> weights{0.23692688505618908751, 0.47862867049936646804,
                                                 0.56888888888888888889, 0.47862867049936646804,
                                                 0.23692688505618908751};
};

// Integral of f over [a, b] with the N-point rule.
template <int N, class F>
double gauss_legendre(F&& f, double a, double b) {
  const double half = 0.5 * (b - a);
  const double mid = 0.5 * (a + b);
  double sum = 0.0;
  for (int i = 0; i < N; ++i)
    sum += GaussLegendreRule<N>::weights[i] * f(mid + half * GaussLegendreRule<N>::nodes[i]);
  return half * sum;
}

}  // namespace nurbsd::planner
