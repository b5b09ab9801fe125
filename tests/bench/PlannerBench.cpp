// Timing goals of the planner core: one interpolation cycle (profile, predictor-corrector, evaluation)
// well under 1 us, and the cost of the arc-length table per knot span.

#include <benchmark/benchmark.h>

#include <memory>

#include "planner/trajectory/BlockInterpolator.hpp"
#include "planner/geometry/ReferenceCurves.hpp"
#include "planner/lookahead/TrapezoidalProfile.hpp"

namespace nurbsd::planner {
namespace {

// Cycles of one block at 40 mm/s, 100 mm/s^2, 1 kHz; the block restarts when it ends (1 in ~10^4 cycles).
void run_cycles(benchmark::State& state, const Nurbs& curve) {
  const ArcLengthTable table(curve);
  TrapezoidalProfile profile;
  TrapezoidalProfile::calculate({table.length(), 0, 0, {40.0, 100.0, 0.0}}, profile);
  auto interpolator = std::make_unique<BlockInterpolator>(table, profile, BlockInterpolator::Options{1e-3, 0.0, {}});
  for (auto _ : state) {
    if (interpolator->done()) {
      state.PauseTiming();
      interpolator = std::make_unique<BlockInterpolator>(table, profile, BlockInterpolator::Options{1e-3, 0.0, {}});
      state.ResumeTiming();
    }
    benchmark::DoNotOptimize(interpolator->next());
  }
}

void BM_CycleCircle(benchmark::State& state) { run_cycles(state, yang_red_circle()); }
void BM_CycleCubicNurbs(benchmark::State& state) { run_cycles(state, sample_cubic()); }
void BM_CycleRationalCubicNurbs(benchmark::State& state) { run_cycles(state, sample_rational_cubic()); }

void build_tables(benchmark::State& state, const Nurbs& curve) {
  const double spans = static_cast<double>(curve.breakpoints().size() - 1);
  for (auto _ : state) {
    const ArcLengthTable table(curve);
    benchmark::DoNotOptimize(table.length());
  }
  // items = knot spans: the report's items_per_second is spans tabulated per second.
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * spans));
}

void BM_TableBuildCircle(benchmark::State& state) { build_tables(state, yang_red_circle()); }
void BM_TableBuildCubicNurbs(benchmark::State& state) { build_tables(state, sample_cubic()); }
void BM_TableBuildRationalCubicNurbs(benchmark::State& state) { build_tables(state, sample_rational_cubic()); }

void BM_NurbsDerivatives(benchmark::State& state) {
  const Nurbs curve = sample_rational_cubic();
  const int order = static_cast<int>(state.range(0));
  double u = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(curve.derivatives(u, order));
    u = u + 0.000123 > 1.0 ? 0.0 : u + 0.000123;
  }
}

BENCHMARK(BM_CycleCircle);
BENCHMARK(BM_CycleCubicNurbs);
BENCHMARK(BM_CycleRationalCubicNurbs);
BENCHMARK(BM_TableBuildCircle)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TableBuildCubicNurbs)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TableBuildRationalCubicNurbs)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_NurbsDerivatives)->Arg(0)->Arg(1)->Arg(3);

}  // namespace
}  // namespace nurbsd::planner
