// Cost per corner of a G64 blend (planning thread, not the real-time path): the closed-form line-line
// case, which still measures its deviation and curvature, and the searched line-arc and NURBS cases;
// and the whole splice per corner (the blend, the trimmed piece and both their arc-length tables).
// Run: build/release/tests/bench/bench_corner_blend

#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "planner/geometry/CircularArc.hpp"
#include "planner/blending/CornerBlend.hpp"
#include "planner/blending/CornerSplice.hpp"
#include "planner/geometry/Line.hpp"
#include "planner/geometry/ReferenceCurves.hpp"

namespace nurbsd::planner {
namespace {

void run(benchmark::State& state, const Curve& first, const Curve& second, double P) {
  const ArcLengthTable a(first);
  const ArcLengthTable b(second);
  const CornerBlend blender({.tolerance = P});
  for (auto _ : state) benchmark::DoNotOptimize(blender.calculate(a, b));
  state.SetItemsProcessed(state.iterations());  // items_per_second = corners per second
}

void BM_CornerLineLine(benchmark::State& state) {
  const Line in({0, 0, 0}, {10, 0, 0});
  const Line out({10, 0, 0}, {10, 10, 0});
  run(state, in, out, 0.05);
}

void BM_CornerCamSegments(benchmark::State& state) {  // 0.01 mm chords, trims bound by half a segment
  const Line in({0, 0, 0}, {0.01, 0, 0});
  const Line out({0.01, 0, 0}, {0.02, 0.0001, 0});
  run(state, in, out, 0.05);
}

void BM_CornerLineArc(benchmark::State& state) {
  const Line in({-10, 0, 0}, {0, 0, 0});
  const CircularArc out({0, 0, 0}, {0, 10, 0}, {-5, 5, 0}, Eigen::Vector3d::UnitZ(), ArcDirection::counter_clockwise);
  run(state, in, out, 0.05);
}

void BM_CornerNurbsLine(benchmark::State& state) {
  const Nurbs in = sample_rational_cubic();
  const Eigen::Vector3d end = in.point(in.u_end());
  const Eigen::Vector3d t = in.derivatives(in.u_end(), 1).d1.normalized();
  const Line out(end, end + 10.0 * t.unitOrthogonal());
  run(state, in, out, 0.05);
}

// A zigzag of lines of length `leg` turning 90 deg at every corner, G64 P0.05, through CornerSplice.
void splice_zigzag(benchmark::State& state, double leg) {
  CornerSplice splice(MotionLimits{});
  std::vector<SplicedSegment> out;
  Eigen::Vector3d at = Eigen::Vector3d::Zero();
  int k = 0;
  for (auto _ : state) {
    const Eigen::Vector3d next = at + leg * (k++ % 2 == 0 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY());
    PathItem item;
    auto line = std::make_unique<const Line>(at, next);
    item.table = std::make_unique<const ArcLengthTable>(*line);
    item.curve = std::move(line);
    item.feed_mm_s = 100.0;
    item.blend_tolerance_mm = 0.05;
    splice.add(item, out);
    out.clear();
    at = next;
  }
  state.SetItemsProcessed(state.iterations());  // corners per second (the line's own table included)
}
void BM_SpliceLineCorners(benchmark::State& state) { splice_zigzag(state, 10.0); }
void BM_SpliceCamCorners(benchmark::State& state) { splice_zigzag(state, 0.01); }  // the pieces between vanish

BENCHMARK(BM_SpliceLineCorners)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SpliceCamCorners)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CornerLineLine)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CornerCamSegments)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CornerLineArc)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CornerNurbsLine)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace nurbsd::planner
