// SCurveProfile::calculate on thousands of random one-axis problems, rest to rest and with start and
// end speeds (zero acceleration at both ends), the set tools/bench hands to Ruckig:
//   bench_scurve                          time per calculation (Google Benchmark)
//   bench_scurve --write-problems=FILE    the problems and our durations, one per line:
//                                         "set length v_start v_end v_max a_max j_max duration"
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

#include "planner/lookahead/SCurveProfile.hpp"

namespace nurbsd::planner {
namespace {

constexpr int problems_per_set = 5000;

// Limits over two to three decades and lengths over four, as machines and blocks vary. Problems whose
// end speed the length cannot reach are left out: we report those instead of planning them, Ruckig
// overshoots and comes back.
std::vector<SCurveProfile::Input> random_problems(bool rest_to_rest) {
  std::mt19937 rng(rest_to_rest ? 1 : 2);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<SCurveProfile::Input> out;
  SCurveProfile scratch;
  while (static_cast<int>(out.size()) < problems_per_set) {
    SCurveProfile::Input in;
    in.limits = {1.0 + 400.0 * u(rng), 10.0 + 5000.0 * u(rng), 100.0 + 100000.0 * u(rng)};
    in.v_start = rest_to_rest ? 0.0 : in.limits.v_max * u(rng);
    in.v_end = rest_to_rest ? 0.0 : in.limits.v_max * u(rng);
    in.length = std::pow(10.0, -2.0 + 4.0 * u(rng));
    if (SCurveProfile::calculate(in, scratch).ok()) out.push_back(in);
  }
  return out;
}

const std::vector<SCurveProfile::Input>& problems(bool rest_to_rest) {
  static const std::vector<SCurveProfile::Input> rest = random_problems(true), moving = random_problems(false);
  return rest_to_rest ? rest : moving;
}

void BM_SCurveRandom(benchmark::State& state) {
  const auto& set = problems(state.range(0) == 0);
  SCurveProfile profile;
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(SCurveProfile::calculate(set[i++ % set.size()], profile));
    benchmark::DoNotOptimize(profile.duration());
  }
  state.SetLabel(state.range(0) == 0 ? "rest_to_rest" : "with_speeds");
}
BENCHMARK(BM_SCurveRandom)->Arg(0)->Arg(1)->ArgName("with_speeds");

int write_problems(const char* path) {
  FILE* f = std::fopen(path, "w");
  if (!f) return std::fprintf(stderr, "cannot write %s\n", path), 1;
  for (int set = 0; set < 2; ++set) {
    for (const SCurveProfile::Input& in : problems(set == 0)) {
      SCurveProfile profile;
      SCurveProfile::calculate(in, profile);
      std::fprintf(f, "%s %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", set == 0 ? "rest_to_rest" : "with_speeds",
                   in.length, in.v_start, in.v_end, in.limits.v_max, in.limits.a_max, in.limits.j_max,
                   profile.duration());
    }
  }
  return std::fclose(f) == 0 ? 0 : 1;
}

}  // namespace
}  // namespace nurbsd::planner

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::strncmp(argv[i], "--write-problems=", 17) == 0) return nurbsd::planner::write_problems(argv[i] + 17);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
