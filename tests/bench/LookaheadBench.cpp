// Lookahead planning throughput: segments planned per second while motion runs; and what one
// S-curve piece costs to plan and to evaluate.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "planner/lookahead/LookaheadPlanner.hpp"

namespace nurbsd::planner {
namespace {

const LookaheadLimits limits{250.0, 2000.0, 50000.0};

// Dense CAM-like output: 0.01 mm segments with small random direction changes, some of which
// limit the junction speed below the feed.
std::vector<PathSegment> cam_chain(std::size_t count, double length) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> angle(0.0, 4.0 * M_PI / 180.0);
  std::vector<PathSegment> segs(count, PathSegment{length, 250.0, {}, 0.0});
  for (PathSegment& s : segs) {
    const double half = std::sin(0.5 * (M_PI - angle(rng)));
    s.junction_v_max = std::sqrt(limits.a_max * 0.01 * half / (1 - half));
  }
  return segs;
}

// A curve's limits: one segment per curve, its limit varying over 0.25 mm table intervals.
std::vector<PathSegment> curves(std::size_t count) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<PathSegment> segs;
  for (std::size_t i = 0; i < count; ++i) {
    PathSegment seg{20.0, 250.0, {}, 50.0 + 200.0 * u(rng)};
    const double k_peak = 0.05 + u(rng);
    for (int k = 1; k <= 80; ++k) {
      const double s = 0.25 * k, kappa = 1e-3 + k_peak * std::exp(-std::pow((s - 10.0) / 3.0, 2));
      seg.limits.push_back({s, std::sqrt(limits.a_max / kappa)});
    }
    segs.push_back(seg);
  }
  return segs;
}

// Streams the segments as the daemon would: top up the window, re-plan, move on one cycle
// of `dt`. Counts segments per second of planning.
void stream(benchmark::State& state, const std::vector<PathSegment>& segs, double dt) {
  std::size_t planned = 0;
  for (auto _ : state) {
    LookaheadPlanner planner(limits);
    std::size_t next = 0;
    double now = 0.0;
    while (next < segs.size() || now < planner.end_time()) {
      while (next < segs.size() && planner.wants_segments(now)) planner.append(segs[next++]);
      planner.plan(now);
      now += dt;
      planner.release_before(now);
    }
    planned += segs.size();
    benchmark::DoNotOptimize(planner.end_time());
  }
  state.SetItemsProcessed(static_cast<int64_t>(planned));
}

void BM_LookaheadCamChain(benchmark::State& state) {
  stream(state, cam_chain(static_cast<std::size_t>(state.range(0)), 0.01), 0.004);
}
BENCHMARK(BM_LookaheadCamChain)->Arg(20000)->Unit(benchmark::kMillisecond);

void BM_LookaheadCurves(benchmark::State& state) {
  stream(state, curves(static_cast<std::size_t>(state.range(0))), 0.004);
}
BENCHMARK(BM_LookaheadCurves)->Arg(200)->Unit(benchmark::kMillisecond);

// One re-plan of a window of that many 0.01 mm segments when nothing new came in.
void BM_LookaheadReplanWindow(benchmark::State& state) {
  const std::vector<PathSegment> segs = cam_chain(static_cast<std::size_t>(state.range(0)), 0.01);
  LookaheadPlanner planner(limits);
  for (const PathSegment& s : segs) planner.append(s);
  for (auto _ : state) benchmark::DoNotOptimize(planner.plan(0.0));
  state.SetItemsProcessed(state.iterations());  // re-plans
}
BENCHMARK(BM_LookaheadReplanWindow)->Arg(200)->Arg(2000)->Unit(benchmark::kMicrosecond);

// The pieces themselves: planning one (reduced peak, a bounded root solve) and one cycle's
// evaluation, which the interpolator does every cycle.
void BM_SCurveCalculate(benchmark::State& state) {
  SCurveProfile p;
  double length = 3.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(SCurveProfile::calculate({length, 40.0, 120.0, {250.0, 2000.0, 50000.0}}, p));
    length = length < 30.0 ? length + 0.01 : 3.0;
  }
}
BENCHMARK(BM_SCurveCalculate);

void BM_SCurveAt(benchmark::State& state) {
  SCurveProfile p;
  SCurveProfile::calculate({100.0, 0.0, 0.0, {250.0, 2000.0, 50000.0}}, p);
  double t = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(p.at(t));
    t = t < p.duration() ? t + 0.001 : 0.0;
  }
}
BENCHMARK(BM_SCurveAt);

}  // namespace
}  // namespace nurbsd::planner

BENCHMARK_MAIN();
