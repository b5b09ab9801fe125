#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <new>

#include "planner/trajectory/BlockInterpolator.hpp"
#include "planner/geometry/ReferenceCurves.hpp"
#include "planner/lookahead/TrapezoidalProfile.hpp"

// Counts heap allocations while armed: the per-cycle path must make none.
namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  if (counting) ++allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace nurbsd::planner {
namespace {

double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

struct CruiseReport {
  double worst_relative = 0.0;
  int cruise_cycles = 0;
  int cycles = 0;
};

// The paper's circle at 40 mm/s, 100 mm/s^2: the speed in cruise measured from consecutive setpoints as the
// arc between them (closed form: radius times angle) divided by the cycle time.
CruiseReport circle_cruise(double hz) {
  const Nurbs circle = yang_red_circle();
  const ArcLengthTable table(circle);
  TrapezoidalProfile profile;
  EXPECT_TRUE(TrapezoidalProfile::calculate({table.length(), 0, 0, {40.0, 100.0, 0.0}}, profile).ok());
  const double cycle = 1.0 / hz;
  BlockInterpolator interpolator(table, profile, {cycle, 0.0, {}});
  CruiseReport r;
  Eigen::Vector3d previous = circle.point(0.0);
  double previous_t = 0.0;
  const double cruise_from = profile.accel_time();
  const double cruise_to = profile.accel_time() + profile.cruise_time();
  while (!interpolator.done()) {
    const Setpoint sp = interpolator.next();
    ++r.cycles;
    EXPECT_NEAR(sp.point.norm(), 200.0, 1e-10);
    EXPECT_NEAR(sp.tangent.dot(sp.point), 0.0, 1e-9);
    if (previous_t >= cruise_from && sp.t <= cruise_to) {
      const double v = 200.0 * angle_between(previous, sp.point) / cycle;
      r.worst_relative = std::max(r.worst_relative, std::abs(v - 40.0) / 40.0);
      ++r.cruise_cycles;
    }
    previous = sp.point;
    previous_t = sp.t;
  }
  return r;
}

TEST(BlockInterpolator, PaperCircleCruiseSpeedWithin1e6At33HzAnd1kHz) {
  for (double hz : {33.3, 1000.0}) {
    const CruiseReport r = circle_cruise(hz);
    std::cout << hz << " Hz: " << r.cycles << " cycles, " << r.cruise_cycles
              << " in cruise, worst relative speed deviation " << r.worst_relative << "\n";
    EXPECT_GT(r.cruise_cycles, 900);
    EXPECT_LT(r.worst_relative, 1e-6) << hz << " Hz";
  }
}

// The rational cubic rest to rest at 250 mm/s, 2000 mm/s^2, 1 kHz.
class RationalCubicBlock : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(TrapezoidalProfile::calculate({table.length(), 0, 0, {250.0, 2000.0, 0.0}}, profile).ok());
  }
  const Nurbs curve = sample_rational_cubic();
  const ArcLengthTable table{curve};
  TrapezoidalProfile profile;
};

TEST_F(RationalCubicBlock, EndsExactlyOnTheEndPointAfterTheProfileDuration) {
  BlockInterpolator interpolator(table, profile, {1e-3, 0.0, {}});
  Setpoint sp;
  double s_prev = 0.0;
  while (!interpolator.done()) {
    sp = interpolator.next();
    EXPECT_GE(sp.path.s, s_prev);
    EXPECT_NEAR(sp.tangent.norm(), 1.0, 1e-12);
    s_prev = sp.path.s;
  }
  EXPECT_TRUE(sp.last);
  EXPECT_EQ(sp.point, curve.point(curve.u_end()));
  EXPECT_EQ(interpolator.cycles(), static_cast<std::size_t>(std::ceil(profile.duration() / 1e-3 - 1e-9)));
  EXPECT_GE(interpolator.time_past_end(), 0.0);
  EXPECT_LT(interpolator.time_past_end(), 1e-3);
  EXPECT_EQ(interpolator.next().point, sp.point) << "stays at the end";
}

TEST_F(RationalCubicBlock, CyclesAllocateNothing) {
  BlockInterpolator interpolator(table, profile, {1e-3, 0.0, {}});
  allocations = 0;
  counting = true;
  while (!interpolator.done()) interpolator.next();
  counting = false;
  EXPECT_EQ(allocations.load(), 0);
}

TEST(BlockInterpolator, RejectsAProfileForAnotherLength) {
  const Nurbs curve = sample_cubic();
  const ArcLengthTable table(curve);
  TrapezoidalProfile profile;
  ASSERT_TRUE(TrapezoidalProfile::calculate({table.length() * 0.9, 0, 0, {250.0, 2000.0, 0.0}}, profile).ok());
  EXPECT_THROW(BlockInterpolator(table, profile, {1e-3, 0.0, {}}), std::invalid_argument);
  EXPECT_THROW(BlockInterpolator(table, profile, {0.0, 0.0, {}}), std::invalid_argument);
}

}  // namespace
}  // namespace nurbsd::planner
