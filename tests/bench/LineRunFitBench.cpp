// Fitting throughput of dense CAM output (issue #4): programmed points per second through
// SplineFit alone (runs of 500 rounded 0.01 mm chords of an R 20 mm circle) and through the whole
// LineRunFitter stage, arc-length tables of the curves included, on 0.01 mm and 0.5 mm chords.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "planner/geometry/Line.hpp"
#include "planner/blending/LineRunFitter.hpp"
#include "planner/blending/SplineFit.hpp"

namespace nurbsd::bench {
namespace {

using Eigen::Vector3d;

Vector3d circle_point(double r, double s) {
  const Vector3d p(r * std::sin(s / r), r - r * std::cos(s / r), 0.0);
  return {std::round(p.x() * 1e4) / 1e4, std::round(p.y() * 1e4) / 1e4, 0.0};
}

void BM_SplineFit(benchmark::State& state) {
  const int points = static_cast<int>(state.range(0));
  std::vector<Vector3d> run;
  for (int i = 0; i < points; ++i) run.push_back(circle_point(20.0, 0.01 * i));
  std::size_t fitted = 0;
  for (auto _ : state) {
    auto fit = planner::fit_spline(run, {});
    benchmark::DoNotOptimize(fit);
    fitted += run.size();
  }
  state.counters["points_per_s"] = benchmark::Counter(static_cast<double>(fitted), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SplineFit)->Arg(100)->Arg(500);

// An endless rounded circle as straight path items, made on demand.
class CircleLines final : public planner::PathSource {
 public:
  CircleLines(double step_mm, std::size_t count) : step_(step_mm), count_(count) {}
  std::optional<planner::PathItem> next() override {
    if (made_ == count_) return std::nullopt;
    const Vector3d a = circle_point(20.0, step_ * made_), b = circle_point(20.0, step_ * ++made_);
    planner::PathItem item;
    auto line = std::make_unique<const planner::Line>(a, b);
    item.table = std::make_unique<const planner::ArcLengthTable>(*line);
    item.curve = std::move(line);
    item.feed_mm_s = 250.0;
    item.line = static_cast<int>(made_);
    return item;
  }

 private:
  double step_;
  std::size_t count_, made_ = 0;
};

void BM_LineRunFitter(benchmark::State& state) {
  const double step = state.range(0) / 100.0;
  constexpr std::size_t lines = 20000;
  std::size_t done = 0, curves = 0;
  for (auto _ : state) {
    CircleLines source(step, lines);
    planner::LineRunFitter fitter(source, {});
    while (auto item = fitter.next()) benchmark::DoNotOptimize(item);
    done += lines;
    curves = fitter.stats().curves;
  }
  state.counters["points_per_s"] = benchmark::Counter(static_cast<double>(done), benchmark::Counter::kIsRate);
  state.counters["curves"] = static_cast<double>(curves);
}
BENCHMARK(BM_LineRunFitter)->Arg(1)->Arg(50)->Unit(benchmark::kMillisecond);  // chords of 0.01 and 0.5 mm

}  // namespace
}  // namespace nurbsd::bench

BENCHMARK_MAIN();
