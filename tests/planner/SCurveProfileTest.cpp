// SCurveProfile against closed-form durations of the textbook cases, and against its own
// definition (numerical integration of at(t), limits, continuity) on random problems.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "planner/lookahead/SCurveProfile.hpp"

namespace nurbsd::planner {
namespace {

constexpr double a_max = 2000.0, j_max = 50000.0;

struct Planned {
  ProfileResult result;
  SCurveProfile profile;
  bool ok() const { return result.ok(); }
};

Planned plan(double length, double v0, double v1, double v_max, double a = a_max, double j = j_max) {
  Planned p;
  p.result = SCurveProfile::calculate({length, v0, v1, {v_max, a, j}}, p.profile);
  return p;
}

TEST(SCurveProfile, RestToRestReachesFeedAndAcceleration) {
  // v = 250 > a^2/j = 80: both limits reached; T = L/v + v/a + a/j.
  const auto r = plan(100.0, 0, 0, 250.0);
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r.profile.duration(), 100.0 / 250 + 250.0 / 2000 + 2000.0 / 50000, 1e-12);
  EXPECT_EQ(r.profile.phase_count(), 7);
  EXPECT_DOUBLE_EQ(r.profile.peak_speed(), 250.0);
}

TEST(SCurveProfile, RestToRestReachesFeedNotAcceleration) {
  // v = 50 < a^2/j: ramps are two jerk phases, each lasts 2 sqrt(v/j); T = L/v + 2 sqrt(v/j).
  const auto r = plan(100.0, 0, 0, 50.0);
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r.profile.duration(), 100.0 / 50 + 2 * std::sqrt(50.0 / 50000), 1e-12);
  EXPECT_EQ(r.profile.phase_count(), 5);
}

TEST(SCurveProfile, RestToRestReachesNeither) {
  // Four jerk phases of tau: L = 2 j tau^3.
  const double length = 0.5;
  const auto r = plan(length, 0, 0, 250.0);
  ASSERT_TRUE(r.ok());
  const double tau = std::cbrt(length / (2 * j_max));
  EXPECT_NEAR(r.profile.duration(), 4 * tau, 1e-12);
  EXPECT_NEAR(r.profile.peak_speed(), j_max * tau * tau, 1e-9);
  EXPECT_EQ(r.profile.phase_count(), 4);
}

TEST(SCurveProfile, RestToRestReachesAccelerationNotFeed) {
  // Peak vp from vp^2/a + vp a/j = L (vp > a^2/j), T = 2 (vp/a + a/j).
  const double length = 20.0;
  const auto r = plan(length, 0, 0, 1000.0);
  ASSERT_TRUE(r.ok());
  const double k = a_max / j_max;
  const double vp = 0.5 * (-a_max * k + std::sqrt(a_max * k * a_max * k + 4 * a_max * length));
  ASSERT_GT(vp, a_max * k);
  EXPECT_NEAR(r.profile.peak_speed(), vp, 1e-9);
  EXPECT_NEAR(r.profile.duration(), 2 * (vp / a_max + k), 1e-12);
}

TEST(SCurveProfile, SingleRampHasTheRampLengthAndTime) {
  for (auto [v0, v1] : {std::pair{10.0, 200.0}, {200.0, 10.0}, {100.0, 130.0}, {0.0, 60.0}}) {
    const double length = SCurveProfile::ramp_length(v0, v1, a_max, j_max);
    const auto r = plan(length, v0, v1, 250.0);
    ASSERT_TRUE(r.ok()) << v0 << " -> " << v1;
    const double dv = std::abs(v1 - v0);
    const double t = dv >= a_max * a_max / j_max ? dv / a_max + a_max / j_max : 2 * std::sqrt(dv / j_max);
    EXPECT_NEAR(r.profile.duration(), t, 1e-9 * t);
    EXPECT_NEAR(r.profile.end_state().v, v1, 1e-12);
  }
}

TEST(SCurveProfile, CruiseOnlyWhenBothEndsAtFeed) {
  const auto r = plan(30.0, 250.0, 250.0, 250.0);
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r.profile.duration(), 30.0 / 250.0, 1e-15);
  EXPECT_EQ(r.profile.phase_count(), 1);
}

TEST(SCurveProfile, ZeroLengthAtRest) {
  const auto r = plan(0.0, 0.0, 0.0, 250.0);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.profile.duration(), 0.0);
  EXPECT_EQ(r.profile.at(1.0).v, 0.0);
}

TEST(SCurveProfile, ReportsSpeedsAboveFeedAndBadLimits) {
  for (const Planned& p : {plan(10, 300, 0, 250), plan(10, 0, 300, 250), plan(10, 0, 0, 250, 0.0),
                           plan(10, 0, 0, 250, a_max, -1), plan(-1, 0, 0, 250), plan(NAN, 0, 0, 250),
                           plan(10, 0, 0, 0), plan(10, -1, 0, 250)}) {
    EXPECT_EQ(p.result.status, ProfileStatus::invalid_input);
    EXPECT_NE(p.result.message.find("SCurveProfile: "), std::string::npos);
  }
  EXPECT_NE(plan(10, 300, 0, 250).result.message.find("v_start 300"), std::string::npos);
  EXPECT_NE(plan(10, 0, 0, 250, a_max, -1).result.message.find("j_max"), std::string::npos);
}

TEST(SCurveProfile, ReportsUnreachableEndSpeedWithoutOvershoot) {
  // Speeding up: 1 mm is not enough for 0 -> 200; the reachable speed needs exactly the length.
  SCurveProfile untouched = plan(5.0, 0.0, 10.0, 250.0).profile;
  const double d_before = untouched.duration();
  ProfileResult r = SCurveProfile::calculate({1.0, 0.0, 200.0, {250.0, a_max, j_max}}, untouched);
  EXPECT_EQ(r.status, ProfileStatus::end_speed_unreachable);
  EXPECT_EQ(untouched.duration(), d_before);  // left unchanged
  EXPECT_LT(r.reachable_end_speed, 200.0);
  EXPECT_NEAR(SCurveProfile::ramp_length(0.0, r.reachable_end_speed, a_max, j_max), 1.0, 1e-12);
  EXPECT_TRUE(plan(1.0, 0.0, r.reachable_end_speed, 250.0).ok());
  // Slowing down: 200 -> 20 needs more than 2 mm; the reachable speed is above the asked one,
  // and a profile to it fits the length.
  r = plan(2.0, 200.0, 20.0, 250.0).result;
  EXPECT_EQ(r.status, ProfileStatus::end_speed_unreachable);
  EXPECT_GT(r.reachable_end_speed, 20.0);
  EXPECT_LT(r.reachable_end_speed, 200.0);
  EXPECT_NEAR(SCurveProfile::ramp_length(200.0, r.reachable_end_speed, a_max, j_max), 2.0, 1e-9);
  EXPECT_TRUE(plan(2.0, 200.0, r.reachable_end_speed, 250.0).ok());
}

TEST(SCurveProfile, MaxRampSpeedInvertsRampLength) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> speed(0.0, 300.0), len(0.0, 50.0);
  // Compared in speed: a tiny speed change on top of a large speed is only known to an ulp of
  // the speed, and the ramp length grows like its square root.
  for (int i = 0; i < 2000; ++i) {
    const double lo = speed(rng), hi = lo + speed(rng) * std::pow(10.0, -6.0 * len(rng) / 50.0);
    const double l = SCurveProfile::ramp_length(lo, hi, a_max, j_max);
    EXPECT_NEAR(SCurveProfile::max_ramp_speed(lo, l, a_max, j_max), hi, 1e-12 * hi) << lo << " " << l;
  }
  EXPECT_EQ(SCurveProfile::max_ramp_speed(30.0, 0.0, a_max, j_max), 30.0);
}

// Integrates at(t) on a fine grid: s(T) = L, v and a are the integrals of a and j, every limit
// holds, and the state is continuous across phase boundaries.
void check_profile_by_integration(const SCurveProfile& p, double v_max, double a_lim, double j_lim,
                                  double length, double v0, double v1) {
  const double t_end = p.duration();
  ASSERT_TRUE(std::isfinite(t_end));
  const int n = 2000;
  const double dt = t_end / n;
  PathState prev = p.at(0.0);
  EXPECT_NEAR(prev.v, v0, 1e-12 * (1 + v0));
  double s_int = 0.0, v_int = prev.v, a_int = prev.a;
  const double tol_v = 1e-9 * v_max, tol_a = 1e-9 * a_lim;
  for (int i = 1; i <= n; ++i) {
    const PathState x = p.at(i * dt);
    // Simpson on each step with the midpoint, exact for the cubic s(t).
    const PathState m = p.at((i - 0.5) * dt);
    s_int += dt / 6.0 * (prev.v + 4 * m.v + x.v);
    v_int += dt / 6.0 * (prev.a + 4 * m.a + x.a);
    a_int += dt / 6.0 * (prev.j + 4 * m.j + x.j);
    ASSERT_LE(x.v, v_max + tol_v);
    ASSERT_GE(x.v, -tol_v);
    ASSERT_LE(std::abs(x.a), a_lim + tol_a);
    ASSERT_LE(std::abs(x.j), j_lim * (1 + 1e-12));
    prev = x;
  }
  const double scale = 1.0 + length;
  // Simpson is exact between jerk switches; each of the <= 6 switches inside a step costs
  // about j dt (in a), j dt^2 (in v), j dt^3 (in s).
  const double jdt = 6 * j_lim * dt;
  EXPECT_NEAR(s_int, length, 1e-10 * scale + jdt * dt * dt);
  EXPECT_NEAR(p.at(t_end).s, length, 1e-9 * scale);
  EXPECT_NEAR(v_int, v1, 1e-9 * (1 + v_max) + jdt * dt);
  EXPECT_NEAR(p.at(t_end).v, v1, 1e-9 * (1 + v_max));
  EXPECT_NEAR(a_int, 0.0, 1e-9 * a_lim + jdt);
  for (int i = 1; i < p.phase_count(); ++i) {
    const double t = p.phase(i).t0, e = 1e-9 * t_end;
    const PathState l = p.at(t - e), r = p.at(t + e);
    EXPECT_NEAR(l.s, r.s, 2 * e * v_max + 1e-12 * scale);
    EXPECT_NEAR(l.v, r.v, 2 * e * a_lim + 1e-9);
    EXPECT_NEAR(l.a, r.a, 2 * e * j_lim + 1e-9);
  }
}

TEST(SCurveProfile, RandomProblemsIntegrateToTheirInput) {
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int ok = 0, unreachable = 0;
  for (int i = 0; i < 3000; ++i) {
    const double v_max = 1.0 + 400.0 * u(rng);
    const double a = 10.0 + 5000.0 * u(rng);
    const double j = 100.0 + 100000.0 * u(rng);
    const double v0 = u(rng) < 0.2 ? 0.0 : v_max * u(rng);
    const double v1 = u(rng) < 0.2 ? 0.0 : v_max * u(rng);
    const double length = std::pow(10.0, -3.0 + 5.0 * u(rng));
    const auto r = plan(length, v0, v1, v_max, a, j);
    ASSERT_TRUE(r.ok() || r.result.status == ProfileStatus::end_speed_unreachable) << r.result.message;
    if (r.ok()) {
      ++ok;
      check_profile_by_integration(r.profile, v_max, a, j, length, v0, v1);
    } else {
      ++unreachable;
      // Never past the requested end speed, and the reported speed can be planned.
      const double best = r.result.reachable_end_speed;
      if (v1 > v0) EXPECT_LE(best, v1); else EXPECT_GE(best, v1);
      const auto again = plan(length, v0, best, v_max, a, j);
      ASSERT_TRUE(again.ok()) << again.result.message;
      check_profile_by_integration(again.profile, v_max, a, j, length, v0, best);
    }
    if (HasFatalFailure()) return;
  }
  EXPECT_GT(ok, 500);
  EXPECT_GT(unreachable, 100);
}

TEST(SCurveProfile, ReleasedAtEndsAtRestAccelerationWithinLimits) {
  const auto r = plan(100.0, 0, 0, 250.0);
  ASSERT_TRUE(r.ok());
  for (double t : {0.01, 0.05, 0.1, 0.3}) {
    const SCurveProfile cut = r.profile.released_at(t);
    const PathState x = r.profile.at(t);
    EXPECT_NEAR(cut.at(t).s, x.s, 1e-12);
    EXPECT_NEAR(cut.end_state().a, 0.0, 1e-9);
    EXPECT_LE(cut.end_state().v, 250.0 + 1e-9);
    EXPECT_GE(cut.end_state().v, x.v);
    // The release is the shortest one: v grows by a^2 / 2j.
    EXPECT_NEAR(cut.end_state().v, x.v + x.a * x.a / (2 * j_max), 1e-9);
  }
}

TEST(SCurveProfile, ReleasedAtEndsAtRestAccelerationWhileSlowingDown) {
  const auto r = plan(100.0, 250, 0, 250.0);
  ASSERT_TRUE(r.ok());
  const double t_ramp = r.profile.duration() - (250.0 / a_max + a_max / j_max);
  for (double dt : {0.01, 0.06, 0.1, 0.16}) {
    const double t = t_ramp + dt;
    const PathState x = r.profile.at(t);
    ASSERT_LT(x.a, 0.0);
    const SCurveProfile cut = r.profile.released_at(t);
    EXPECT_LE(cut.phase_count(), SCurveProfile::max_phases);
    EXPECT_NEAR(cut.end_state().a, 0.0, 1e-9);
    EXPECT_NEAR(cut.end_state().v, x.v - x.a * x.a / (2 * j_max), 1e-9);
    EXPECT_GE(cut.end_state().v, 0.0);
  }
}

TEST(SCurveProfile, SpeedAtLengthMatchesTimeDomain) {
  const auto r = plan(40.0, 30, 120, 250.0);
  ASSERT_TRUE(r.ok());
  for (int i = 0; i <= 400; ++i) {
    const double t = r.profile.duration() * i / 400;
    const PathState x = r.profile.at(t);
    EXPECT_NEAR(r.profile.time_at_length(x.s), t, 1e-9);
    EXPECT_NEAR(r.profile.speed_at_length(x.s), x.v, 1e-7);
  }
}

}  // namespace
}  // namespace nurbsd::planner
