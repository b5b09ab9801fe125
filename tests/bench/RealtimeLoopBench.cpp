// Wake-up latency and per-cycle compute of the real-time loop at 1 kHz on this machine, reported as
// counters (p50/p99/max, microseconds). Two loads: an empty cycle, and the CANopen master for six
// CiA 402 drives on an allocation-free in-bench bus whose drives answer every SYNC at once.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>

#include <fmt/format.h>

#include "hal/CanOpenMaster.hpp"
#include "hal/RealtimeLoop.hpp"
#include "tests/hal/InstantDrivesBus.hpp"

namespace {

using namespace nurbsd::hal;
using nurbsd::hal::test::InstantDrivesBus;

struct EmptyCycle final : CycleHardware, CycleCallback {
  std::array<double, 1> actual{}, target{};
  JointIo io{actual, target, true, false};
  void read(const CycleContext&) noexcept override {}
  void write(const CycleContext&) noexcept override {}
  void update(const CycleContext&, JointIo&) noexcept override {}
  JointIo& joints() noexcept override { return io; }
};

// Stands in for the interpolator: a circle in X/Y once the drives are enabled.
struct CircleCallback final : CycleCallback {
  double t = 0;
  void update(const CycleContext& c, JointIo& j) noexcept override {
    if (!j.enabled) return;
    t += c.period_s;
    for (std::size_t i = 0; i < j.target.size(); ++i) j.target[i] = 50.0 * std::sin(t + double(i));
  }
};

void report(benchmark::State& state, const RealtimeLoop::Stats& s) {
  auto us = [](std::int64_t ns) { return double(ns) / 1000.0; };
  state.counters["wake_p50_us"] = us(s.wake_latency.quantile_ns(0.50));
  state.counters["wake_p99_us"] = us(s.wake_latency.quantile_ns(0.99));
  state.counters["wake_max_us"] = us(s.wake_latency.max_ns());
  state.counters["compute_p50_us"] = us(s.compute.quantile_ns(0.50));
  state.counters["compute_p99_us"] = us(s.compute.quantile_ns(0.99));
  state.counters["compute_max_us"] = us(s.compute.max_ns());
  state.counters["overruns"] = double(s.overruns);
  state.counters["sched_fifo"] = s.realtime_scheduling ? 1 : 0;
  state.counters["mlocked"] = s.memory_locked ? 1 : 0;
}

constexpr std::int64_t cycles = 5000;  // 5 s at 1 kHz

void bench_realtime_loop_empty(benchmark::State& state) {
  for (auto _ : state) {
    EmptyCycle cycle;
    RealtimeLoop loop(cycle, cycle, {.hz = 1000, .fifo_priority = 80, .cycles = cycles});
    loop.start();
    loop.wait();
    report(state, loop.stats());
  }
}

void bench_realtime_loop_canopen_6_drives(benchmark::State& state) {
  for (auto _ : state) {
    BusConfig config;
    config.cycle_hz = 1000;
    for (int j = 0; j < 6; ++j) {
      config.joints.push_back(fmt::format("A{}", j + 1));
      config.drives.push_back(DriveMapping{std::uint8_t(j + 1), config.joints.back(), std::size_t(j), 1000.0, 1, 0});
    }
    InstantDrivesBus bus(6);
    CanOpenMaster master(bus, config);
    CircleCallback circle;
    master.request_enable();
    RealtimeLoop loop(master, circle, {.hz = 1000, .fifo_priority = 80, .cycles = cycles});
    loop.start();
    loop.wait();
    report(state, loop.stats());
    if (master.has_fault() || !master.enabled()) state.SkipWithError(describe(master.fault()).c_str());
  }
}

}  // namespace

BENCHMARK(bench_realtime_loop_empty)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(bench_realtime_loop_canopen_6_drives)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
