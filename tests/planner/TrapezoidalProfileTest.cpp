#include <gtest/gtest.h>

#include <cmath>

#include "planner/lookahead/TrapezoidalProfile.hpp"

namespace nurbsd::planner {
namespace {

TrapezoidalProfile::Input input(double length, double v0, double v1, double vmax = 40, double amax = 100) {
  return {length, v0, v1, {vmax, amax, 0.0}};
}

// Samples the profile densely: limits never exceeded, s continuous and monotone, v = ds/dt, a = dv/dt.
void expect_consistent(const TrapezoidalProfile& p, const TrapezoidalProfile::Input& in) {
  const int n = 20000;
  const double dt = p.duration() / n;
  PathState prev = p.at(0.0);
  EXPECT_EQ(prev.s, 0.0);
  EXPECT_NEAR(prev.v, in.v_start, 1e-12);
  for (int i = 1; i <= n; ++i) {
    const PathState st = p.at(i * dt);
    EXPECT_LE(st.v, in.limits.v_max * (1 + 1e-12));
    EXPECT_GE(st.v, -1e-12);
    EXPECT_LE(std::abs(st.a), in.limits.a_max);
    EXPECT_GE(st.s, prev.s - 1e-12);
    // Trapezoid rule for the distance: exact for a piecewise-linear v, except across a corner.
    EXPECT_NEAR(st.s - prev.s, 0.5 * (st.v + prev.v) * dt, in.limits.a_max * dt * dt + 1e-12);
    prev = st;
  }
  EXPECT_EQ(p.at(p.duration()).s, in.length);
  EXPECT_NEAR(p.at(p.duration()).v, in.v_end, 1e-9);
  EXPECT_EQ(p.at(p.duration() + 1.0).s, in.length) << "after the end, the end";
}

TEST(TrapezoidalProfile, RestToRestReachesTheFeed) {
  TrapezoidalProfile p;
  const auto in = input(100.0, 0, 0);
  ASSERT_TRUE(TrapezoidalProfile::calculate(in, p).ok());
  EXPECT_DOUBLE_EQ(p.peak_speed(), 40.0);
  EXPECT_DOUBLE_EQ(p.accel_time(), 0.4);
  EXPECT_DOUBLE_EQ(p.decel_time(), 0.4);
  EXPECT_NEAR(p.cruise_time(), (100.0 - 16.0) / 40.0, 1e-12);  // 8 mm each ramp
  expect_consistent(p, in);
}

TEST(TrapezoidalProfile, TriangularWhenTheFeedIsNotReached) {
  TrapezoidalProfile p;
  const auto in = input(9.0, 0, 0);
  ASSERT_TRUE(TrapezoidalProfile::calculate(in, p).ok());
  EXPECT_NEAR(p.peak_speed(), 30.0, 1e-12);  // v^2 = a L
  EXPECT_EQ(p.cruise_time(), 0.0);
  expect_consistent(p, in);
}

TEST(TrapezoidalProfile, AnyStartToAnyEndSpeed) {
  for (auto in : {input(50, 10, 30), input(50, 35, 5), input(4, 20, 25), input(12, 40, 40), input(0, 15, 15),
                  input(6, 30, 0)}) {
    TrapezoidalProfile p;
    const ProfileResult r = TrapezoidalProfile::calculate(in, p);
    ASSERT_TRUE(r.ok()) << r.message;
    expect_consistent(p, in);
  }
}

TEST(TrapezoidalProfile, ExactlyReachableEndSpeedIsOnePureRamp) {
  TrapezoidalProfile p;
  const auto in = input(8.0, 0, 40);  // 40^2 = 2 * 100 * 8
  ASSERT_TRUE(TrapezoidalProfile::calculate(in, p).ok());
  EXPECT_NEAR(p.duration(), 0.4, 1e-12);
  expect_consistent(p, in);
}

TEST(TrapezoidalProfile, UnreachableEndSpeedIsReportedWithTheReachableOne) {
  TrapezoidalProfile p;
  ProfileResult up = TrapezoidalProfile::calculate(input(2.0, 0, 40), p);
  EXPECT_EQ(up.status, ProfileStatus::end_speed_unreachable);
  EXPECT_NEAR(up.reachable_end_speed, 20.0, 1e-12);
  EXPECT_NE(up.message.find("out of reach"), std::string::npos);
  ProfileResult down = TrapezoidalProfile::calculate(input(4.5, 40, 0), p);
  EXPECT_EQ(down.status, ProfileStatus::end_speed_unreachable);
  EXPECT_NEAR(down.reachable_end_speed, std::sqrt(1600.0 - 900.0), 1e-12);
  EXPECT_EQ(p.duration(), 0.0) << "nothing half-done: out untouched";
}

TEST(TrapezoidalProfile, InvalidInputIsRefusedNotClamped) {
  TrapezoidalProfile p;
  EXPECT_EQ(TrapezoidalProfile::calculate(input(-1, 0, 0), p).status, ProfileStatus::invalid_input);
  EXPECT_EQ(TrapezoidalProfile::calculate(input(10, 50, 0), p).status, ProfileStatus::invalid_input);
  EXPECT_EQ(TrapezoidalProfile::calculate(input(10, 0, 41), p).status, ProfileStatus::invalid_input);
  EXPECT_EQ(TrapezoidalProfile::calculate(input(10, 0, 0, 0), p).status, ProfileStatus::invalid_input);
  EXPECT_EQ(TrapezoidalProfile::calculate(input(10, 0, 0, 40, NAN), p).status, ProfileStatus::invalid_input);
  const ProfileResult r = TrapezoidalProfile::calculate(input(10, 50, 0), p);
  EXPECT_NE(r.message.find("v_start 50"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace nurbsd::planner
