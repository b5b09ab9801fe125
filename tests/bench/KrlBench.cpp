// KRL parsing throughput (LIN lines per second) and the per-cycle cost of the orientation modes.
#include <benchmark/benchmark.h>

#include <sstream>
#include <string>

#include "interp/krl/KrlInterpreter.hpp"
#include "planner/geometry/CircularArc.hpp"
#include "planner/orientation/RotationalInterpolation.hpp"

namespace {

std::string lin_program(int lines) {
  std::string text = "DEF bench()\nPTP {X 0, Y 0, Z 0, A 0, B 90, C 0}\n$VEL.CP = 0.2\n";
  for (int i = 0; i < lines; ++i)
    text += "LIN {X " + std::to_string(i % 100) + ".125, Y " + std::to_string(i % 37) + ".5, Z 1.0, A 0, B 90, C 0} C_DIS\n";
  return text + "END\n";
}

void bench_krl_lin_lines(benchmark::State& state) {
  const std::string text = lin_program(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    std::istringstream in(text);
    nurbsd::interp::krl::KrlInterpreter krl(in, "bench.src");
    int n = 0;
    while (krl.next_block()) ++n;
    benchmark::DoNotOptimize(n);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(bench_krl_lin_lines)->Arg(100000)->Unit(benchmark::kMillisecond);

void bench_orientation_cycle(benchmark::State& state) {
  using namespace nurbsd::planner;
  const CircularArc arc({50, 0, 0}, {-50, 0, 40}, {0, 0, 0}, {0, 0, 1}, ArcDirection::counter_clockwise, 1);
  RotationalInterpolationInput in;
  in.mode = static_cast<OrientationMode>(state.range(0));
  in.target = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  in.path_length_mm = 500;
  const auto r = make_rotational_interpolation(in, arc);
  double s = 0;
  for (auto _ : state) {
    s = s > 1 ? 0 : s + 1e-4;
    const CurveDerivatives d = arc.derivatives(s);
    benchmark::DoNotOptimize(r->orientation(s, d));
    benchmark::DoNotOptimize(r->angular_rate(s, d));
  }
  state.SetLabel(to_string(in.mode));
}
BENCHMARK(bench_orientation_cycle)->DenseRange(0, 4);

}  // namespace

BENCHMARK_MAIN();
