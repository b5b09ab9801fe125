// PathPlanner's operator actions as the daemon's planning thread uses them: the interpolator runs on
// the same thread, and hold, resume, override and abort act at its time. Checked from the setpoints:
// nothing before the action changes, the path is never left, speed, acceleration and jerk along the
// path stay inside the limits (finite differences of s), and the motion ends where it must.

#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <functional>
#include <vector>

#include "planner/geometry/Line.hpp"
#include "planner/trajectory/PathInterpolator.hpp"
#include "planner/trajectory/PathPlanner.hpp"

namespace nurbsd::planner {
namespace {

class LineSource : public PathSource {
 public:
  explicit LineSource(double length) : length_(length) {}
  std::optional<PathItem> next() override {
    if (done_) return std::nullopt;
    done_ = true;
    PathItem i;
    auto line = std::make_unique<const Line>(Eigen::Vector3d::Zero(), Eigen::Vector3d(length_, 0, 0));
    i.table = std::make_unique<const ArcLengthTable>(*line);
    i.curve = std::move(line);
    i.feed_mm_s = 50.0;
    i.line = 1;
    return i;
  }

 private:
  double length_;
  bool done_ = false;
};

PathPlannerOptions options() {
  PathPlannerOptions o;  // 1 kHz, 250 mm/s, 1500 mm/s^2, 50000 mm/s^3
  return o;
}

// The run: one setpoint per cycle as the daemon's JobPlanner makes them; `act(t, planner)` is asked
// before every cycle. Returns the setpoints up to the last (at most max_s of motion).
std::vector<PathSetpoint> run(double length, const std::function<void(double, PathPlanner&)>& act, double max_s = 20) {
  LineSource source(length);
  PathPlanner planner(source, options());
  PathInterpolator interpolator(options().limits.cycle_s, Eigen::Vector3d::Zero());
  std::vector<PathSetpoint> out;
  while (interpolator.time() < max_s) {
    act(interpolator.time(), planner);
    planner.keep_from(interpolator.time());
    planner.plan_until(interpolator.time() + interpolator.cycle());
    PathSetpoint sp;
    EXPECT_TRUE(interpolator.step(planner.segments(), planner.pieces(), planner.finished() || planner.standing(), sp));
    planner.release(interpolator.segments_passed(), interpolator.pieces_passed());
    interpolator.forget(interpolator.segments_passed(), interpolator.pieces_passed());
    out.push_back(sp);
    if (sp.last && planner.finished()) break;
  }
  return out;
}

// Speed, acceleration and jerk from s by finite differences, against the limits (with rounding slack).
void expect_within_limits(const std::vector<PathSetpoint>& sp, double v_max) {
  const double T = options().limits.cycle_s, a_max = options().limits.max_accel_mm_s2,
               j_max = options().limits.max_jerk_mm_s3;
  for (std::size_t i = 3; i < sp.size(); ++i) {
    const double v = (sp[i].path.s - sp[i - 1].path.s) / T;
    const double a = (sp[i].path.s - 2 * sp[i - 1].path.s + sp[i - 2].path.s) / (T * T);
    const double j = (sp[i].path.s - 3 * sp[i - 1].path.s + 3 * sp[i - 2].path.s - sp[i - 3].path.s) / (T * T * T);
    ASSERT_LE(v, v_max * (1 + 1e-6) + 1e-6) << "cycle " << i;
    ASSERT_GE(v, -1e-9) << "cycle " << i << ": backwards on the path";
    ASSERT_LE(std::abs(a), a_max * 1.001 + 1e-3) << "cycle " << i;
    ASSERT_LE(std::abs(j), j_max * 1.001 + 1.0) << "cycle " << i;
    ASSERT_NEAR(sp[i].machine.y(), 0.0, 1e-12);
  }
}

TEST(PathPlannerActions, HoldStopsOnThePathAndResumeRunsToTheEnd) {
  const auto plain = run(100, [](double, PathPlanner&) {});
  bool held = false, resumed = false;
  double held_at = 0;
  const auto sp = run(100, [&](double t, PathPlanner& p) {
    if (!held && t >= 0.5) held = p.hold(t), held_at = t;
    if (held && !resumed && t >= 2.0) resumed = p.resume(t);
  });
  ASSERT_TRUE(held && resumed);
  // Before the hold the motion is that of the run without it.
  const auto n = std::size_t(held_at / options().limits.cycle_s);
  for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(sp[i].path.s, plain[i].path.s) << "cycle " << i;
  // Standing still between the stop and the resume, short of the end.
  const PathSetpoint& at_rest = sp[std::size_t(1.9 / options().limits.cycle_s)];
  EXPECT_EQ(at_rest.path.v, 0.0);
  EXPECT_LT(at_rest.path.s, 100.0);
  EXPECT_GT(at_rest.path.s, plain[n].path.s);
  EXPECT_EQ(sp[std::size_t(1.5 / options().limits.cycle_s)].path.s, at_rest.path.s);
  expect_within_limits(sp, 50.0);
  EXPECT_NEAR(sp.back().path.s, 100.0, 1e-9);
  // The hold took about 1.5 s more than the plain run.
  EXPECT_GT(sp.size(), plain.size() + 1000);
}

TEST(PathPlannerActions, OverrideHalvesTheFeedWhileMoving) {
  bool set = false;
  const auto sp = run(100, [&](double t, PathPlanner& p) {
    if (!set && t >= 0.5) set = p.set_override(0.5, t);
  });
  ASSERT_TRUE(set);
  EXPECT_NEAR(sp[std::size_t(1.0 / options().limits.cycle_s)].path.v, 25.0, 1e-6);
  expect_within_limits(sp, 50.0);
  EXPECT_NEAR(sp.back().path.s, 100.0, 1e-9);
}

TEST(PathPlannerActions, AbortStopsShortOfTheEndAndFinishes) {
  bool aborted = false;
  const auto sp = run(100, [&](double t, PathPlanner& p) {
    if (!aborted && t >= 0.8) aborted = p.abort(t);
  });
  ASSERT_TRUE(aborted);
  ASSERT_TRUE(sp.back().last);
  EXPECT_EQ(sp.back().path.v, 0.0);
  EXPECT_LT(sp.back().path.s, 60.0);
  expect_within_limits(sp, 50.0);
  // The fastest stop from 50 mm/s at 1500 mm/s^2, 50000 mm/s^3 is over well within half a second.
  EXPECT_LT(sp.back().t, 0.8 + 0.5);
}

TEST(PathPlannerActions, OverrideZeroStandsUntilRaised) {
  bool zero = false, back = false;
  const auto sp = run(100, [&](double t, PathPlanner& p) {
    if (!zero && t >= 0.5) zero = p.set_override(0.0, t);
    if (zero && !back && t >= 1.5) back = p.set_override(1.0, t);
  });
  ASSERT_TRUE(zero && back);
  EXPECT_EQ(sp[std::size_t(1.4 / options().limits.cycle_s)].path.v, 0.0);
  expect_within_limits(sp, 50.0);
  EXPECT_NEAR(sp.back().path.s, 100.0, 1e-9);
}

}  // namespace
}  // namespace nurbsd::planner
