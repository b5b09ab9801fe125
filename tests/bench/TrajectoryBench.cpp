// Planning throughput of the program path (interpreter -> curves and tables -> segment limits ->
// lookahead -> published pieces), in blocks per second, on a 1M-line CAM file (short G1, G3 arcs,
// some G6.2) and on a file of G06.2 curves; with the process's peak memory, which must not grow with
// the program (the process's: run one benchmark per process, --benchmark_filter, for its own).
// Programs are made on demand by streambufs, so no file is stored. A failed re-plan is a bug.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <istream>
#include <limits>
#include <string>

#include "CamProgramSource.hpp"
#include "interp/GcodeInterpreter.hpp"
#include "interp/ProgramPathSource.hpp"
#include "planner/blending/LineRunFitter.hpp"
#include "planner/trajectory/PathPlanner.hpp"
#include "planner/trajectory/Trajectory.hpp"

namespace nurbsd::bench {
namespace {

// Fanuc G06.2 cubics, 8 control points each with weights 0.5..2, one after the other.
class NurbsProgramSource : public std::streambuf {
 public:
  explicit NurbsProgramSource(long curves) : curves_(curves) {}

 protected:
  int_type underflow() override {
    if (!make_line()) return traits_type::eof();
    setg(line_.data(), line_.data(), line_.data() + line_.size());
    return traits_type::to_int_type(line_[0]);
  }

 private:
  bool make_line() {
    char buf[160];
    int n = 0;
    if (line_no_ == 0) n = std::snprintf(buf, sizeof buf, "G21 G90 G17 G64 G54\nG1 X0 Y0 F6000\n");
    else {
      const long curve = (line_no_ - 1) / 12, i = (line_no_ - 1) % 12;
      if (curve >= curves_) return false;
      static constexpr double knots[] = {0, 0, 0, 0, 1, 2, 3, 4, 5, 5, 5, 5};
      if (i < 8) {
        if (i > 0) x_ += 2.0, y_ = 3.0 * std::sin(0.7 * x_), x_ = x_ > 200 ? -200 : x_;
        const double w = 0.5 + 1.5 * std::abs(std::sin(1.3 * x_ + i));
        n = std::snprintf(buf, sizeof buf, "%sK%g X%.4f Y%.4f R%.3f\n", i == 0 ? "G06.2 P4 " : "", knots[i], x_, y_,
                          i == 0 ? 1.0 : w);
      } else {
        n = std::snprintf(buf, sizeof buf, "K%g\n", knots[i]);
      }
    }
    ++line_no_;
    line_.assign(buf, static_cast<std::size_t>(n));
    return true;
  }

  long curves_;
  long line_no_ = 0;
  double x_ = 0, y_ = 0;
  std::string line_;
};

// This process's peak resident set (VmHWM), not getrusage's ru_maxrss: that one survives exec and so
// reports the parent's peak when it was the larger (tools/bench starts this from Python).
double peak_rss_mb() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

planner::PathPlannerOptions options() {
  planner::PathPlannerOptions o;
  o.limits.axes = {planner::AxisLimit{300, 3000}, planner::AxisLimit{300, 3000}, planner::AxisLimit{150, 2000}};
  return o;
}

// The planning side alone, as the daemon's planning thread runs it; what is published is freed
// at once (no interpolator holds on to it). fit: runs of short lines fitted first, as nurbs-plan does.
template <class Source>
void plan_program(benchmark::State& state, long size, bool fit = false) {
  std::size_t blocks = 0;
  for (auto _ : state) {
    Source text(size);
    std::istream in(&text);
    interp::GcodeInterpreter interpreter(in, "bench.ngc");
    interp::ProgramPathSource source(interpreter, Eigen::Vector3d::Zero());
    planner::LineRunFitterOptions fit_options;
    fit_options.tolerance_mm = fit ? 0.005 : 0.0;
    planner::LineRunFitter fitter(source, fit_options);
    planner::PathPlanner planner(fitter, options());
    for (double t = 1.0; !planner.finished(); t += 1.0) {
      planner.plan_until(t);
      planner.release(planner.segments().size(), planner.pieces().size());
    }
    blocks += source.blocks();
    state.counters["motion_s"] = planner.published_until();
    state.counters["segments"] = static_cast<double>(planner.stats().segments);
    state.counters["replans"] = static_cast<double>(planner.stats().replans);
    state.counters["blends"] = static_cast<double>(planner.stats().blends);
    state.counters["failed_replans"] = static_cast<double>(planner.stats().failed_replans);
  }
  state.counters["blocks_per_s"] = benchmark::Counter(static_cast<double>(blocks), benchmark::Counter::kIsRate);
  state.counters["peak_rss_MB"] = peak_rss_mb();
}

void BM_PlanCamProgram(benchmark::State& state) { plan_program<CamProgramSource>(state, state.range(0)); }
// 20k: tools/bench's size (its per-block figures, re-plans per block included, match 100k's and 1M's);
// 100k and 1M: tools/bench --full.
BENCHMARK(BM_PlanCamProgram)->Arg(20000)->Arg(100000)->Arg(1000000)->Iterations(1)->Unit(benchmark::kSecond);

void BM_PlanCamProgramFitted(benchmark::State& state) { plan_program<CamProgramSource>(state, state.range(0), true); }
BENCHMARK(BM_PlanCamProgramFitted)->Arg(20000)->Arg(100000)->Arg(1000000)->Iterations(1)->Unit(benchmark::kSecond);

// The same program with its corners kept (G64 P0: no blend), for the cost of blending them.
struct UnblendedCamProgramSource : CamProgramSource {
  explicit UnblendedCamProgramSource(long lines) : CamProgramSource(lines, "G21 G17 G40 G49 G54 G80 G90 G94 G64 P0\n") {}
};
void BM_PlanCamProgramUnblended(benchmark::State& state) { plan_program<UnblendedCamProgramSource>(state, state.range(0)); }
// Memory flatness: the same streamed planning at 10x the length must not need more memory.
BENCHMARK(BM_PlanCamProgramUnblended)->Arg(10000)->Arg(100000)->Arg(1000000)->Iterations(1)->Unit(benchmark::kSecond);

void BM_PlanNurbsProgram(benchmark::State& state) { plan_program<NurbsProgramSource>(state, state.range(0)); }
BENCHMARK(BM_PlanNurbsProgram)->Arg(2000)->Arg(10000)->Arg(100000)->Iterations(1)->Unit(benchmark::kSecond);

// Planning and interpolation together, every 1 ms cycle, as nurbs-plan runs them.
void BM_TrajectoryNurbsProgram(benchmark::State& state) {
  std::size_t cycles = 0;
  for (auto _ : state) {
    NurbsProgramSource text(state.range(0));
    std::istream in(&text);
    interp::GcodeInterpreter interpreter(in, "bench.ngc");
    interp::ProgramPathSource source(interpreter, Eigen::Vector3d::Zero());
    planner::Trajectory trajectory(source, options(), Eigen::Vector3d::Zero());
    planner::PathSetpoint sp;
    while (trajectory.next(sp)) ++cycles;
  }
  state.counters["cycles_per_s"] = benchmark::Counter(static_cast<double>(cycles), benchmark::Counter::kIsRate);
  state.counters["peak_rss_MB"] = peak_rss_mb();
}
BENCHMARK(BM_TrajectoryNurbsProgram)->Arg(1000)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
}  // namespace nurbsd::bench

BENCHMARK_MAIN();
