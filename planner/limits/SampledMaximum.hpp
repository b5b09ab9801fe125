#pragma once
// The largest value of a function on [a, b]: dense sampling finds the peak's neighbourhood, a
// golden-section search between the neighbours of the best sample refines it (24 steps shrink that
// bracket 1e5-fold; near a smooth peak the value is then off by ~1e-10 of its curvature times spacing^2). Bounded work (samples + 1
// + refinement evaluations), and a true maximum wherever the function has one peak per sample spacing.

#include <algorithm>
#include <cmath>

namespace nurbsd::planner {

struct SampledPeak {
  double at = 0.0;
  double value = 0.0;
};

template <class Function>
SampledPeak sampled_maximum(const Function& f, double a, double b, int samples, int refinements = 24) {
  const double step = (b - a) / samples;
  SampledPeak best{a, f(a)};
  int best_i = 0;
  for (int i = 1; i <= samples; ++i) {
    const double t = i == samples ? b : a + i * step;
    const double v = f(t);
    if (v > best.value) best = {t, v}, best_i = i;
  }
  double lo = a + std::max(best_i - 1, 0) * step;
  double hi = std::min(a + (best_i + 1) * step, b);
  constexpr double ratio = 0.6180339887498949;  // 1/golden ratio
  double x1 = hi - ratio * (hi - lo);
  double x2 = lo + ratio * (hi - lo);
  double f1 = f(x1);
  double f2 = f(x2);
  for (int k = 0; k < refinements; ++k) {
    if (f1 > best.value) best = {x1, f1};
    if (f2 > best.value) best = {x2, f2};
    if (f1 < f2) {
      lo = x1, x1 = x2, f1 = f2;
      x2 = lo + ratio * (hi - lo), f2 = f(x2);
    } else {
      hi = x2, x2 = x1, f2 = f1;
      x1 = hi - ratio * (hi - lo), f1 = f(x1);
    }
  }
  if (f1 > best.value) best = {x1, f1};
  if (f2 > best.value) best = {x2, f2};
  return best;
}

}  // namespace nurbsd::planner
