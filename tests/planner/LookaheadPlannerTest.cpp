// LookaheadPlanner on abstract paths, streamed the way the daemon will feed it: segments are
// appended while motion runs, the plan is re-planned every few milliseconds, and what was
// executed is recorded piece by piece. Checked against the test's own reading of the limits
// (dense sampling), for continuity, for being able to stop, and for time against an
// acceleration-limited lower bound computed here on a fine grid.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <random>
#include <vector>

#include "planner/lookahead/LookaheadPlanner.hpp"

namespace nurbsd::planner {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
const LookaheadLimits limits{250.0, 2000.0, 50000.0};

// The speed limit the test reads from the segments itself: stretches [a, b) with a limit, and
// points (junctions) with a limit.
struct Limits {
  struct Stretch { double a, b, v; };
  std::vector<Stretch> stretches;
  std::vector<std::pair<double, double>> points;
  double end = 0.0;
};

Limits read_limits(const std::vector<PathSegment>& segments, double override, double v_machine, double s_start = 0.0) {
  Limits out;
  double s = s_start;
  for (const PathSegment& seg : segments) {
    const double feed = std::min(seg.feed * override, v_machine);
    if (seg.limits.empty()) {
      out.stretches.push_back({s, s + seg.length, feed});
    } else {
      double a = s;
      for (const SpeedLimitInterval& in : seg.limits) {
        out.stretches.push_back({a, s + in.s_end, std::min(feed, in.v_max)});
        a = s + in.s_end;
      }
    }
    s += seg.length;
    out.points.push_back({s, seg.junction_v_max});
  }
  out.end = s;
  return out;
}

// Acceleration-limited time-optimal motion (jerk ignored) over a fine grid: forward and
// backward passes on v^2, from rest to rest. A lower bound for any motion within the limits.
double lower_bound_time(const Limits& lim, double a_max, double cells_per_mm) {
  // A stretch's limit holds on every node of its cells; its end node takes the lower of the two.
  std::vector<double> s{0.0}, cap{0.0};
  for (const Limits::Stretch& st : lim.stretches) {
    const int cells = std::max(1, static_cast<int>(std::ceil((st.b - st.a) * cells_per_mm)));
    cap.back() = std::min(cap.back(), st.v);
    for (int i = 1; i <= cells; ++i) {
      s.push_back(st.a + (st.b - st.a) * i / cells);
      cap.push_back(st.v);
    }
  }
  // Junction points sit on stretch ends, which are grid nodes.
  std::size_t node = 0;
  for (const auto& [sp, v] : lim.points) {
    while (node < s.size() && s[node] < sp - 1e-9) ++node;
    if (node < s.size()) cap[node] = std::min(cap[node], v);
  }
  cap.front() = 0.0;
  cap.back() = 0.0;
  std::vector<double> v2(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) v2[i] = cap[i] * cap[i];
  for (std::size_t i = 1; i < s.size(); ++i) v2[i] = std::min(v2[i], v2[i - 1] + 2 * a_max * (s[i] - s[i - 1]));
  for (std::size_t i = s.size() - 1; i-- > 0;) v2[i] = std::min(v2[i], v2[i + 1] + 2 * a_max * (s[i + 1] - s[i]));
  double t = 0.0;
  for (std::size_t i = 1; i < s.size(); ++i) {
    const double vs = std::sqrt(v2[i - 1]) + std::sqrt(v2[i]);
    if (vs > 0.0) t += 2 * (s[i] - s[i - 1]) / vs;
  }
  return t;
}

// Streams the segments into a planner and records the executed pieces.
struct StreamedRun {
  std::vector<PlannedPiece> executed;
  double total_time = 0.0;
  int failed_plans = 0;
  int not_stoppable = 0;
};

using Event = std::function<void(LookaheadPlanner&, double now)>;
using PlanCheck = std::function<void(const LookaheadPlanner&, double now)>;

// The path starts at s_start; after_plan, if given, sees the planner after every re-plan.
StreamedRun stream(const std::vector<PathSegment>& segments, const std::vector<std::pair<double, Event>>& events = {},
           double dt = 0.004, LookaheadLimits lim = limits, double s_start = 0.0, const PlanCheck& after_plan = {}) {
  LookaheadPlanner planner(lim, s_start);
  StreamedRun run;
  std::size_t next = 0, next_event = 0;
  double now = 0.0;
  for (int step = 0; step < 2000000; ++step) {
    while (next < segments.size() && planner.wants_segments(now)) planner.append(segments[next++]);
    if (!planner.plan(now)) ++run.failed_plans;
    if (after_plan) after_plan(planner, now);
    while (next_event < events.size() && events[next_event].first <= now) events[next_event++].second(planner, now);
    // After every re-plan the plan ends at rest at the end of the known path (or earlier, when
    // holding or aborting).
    if (!planner.pieces().empty()) {
      const PlannedPiece& last = planner.pieces().back();
      if (last.profile.end_speed() != 0.0 || last.s_end() > planner.known_end() * (1 + 1e-12) + 1e-9)
        ++run.not_stoppable;
    }
    now += dt;
    for (const PlannedPiece& p : planner.pieces())
      if (p.t_end() <= now && (run.executed.empty() || p.t0 >= run.executed.back().t_end() - 1e-12))
        run.executed.push_back(p);
    planner.release_before(now);
    if (next == segments.size() && next_event == events.size() && now >= planner.end_time() &&
        !planner.holding())
      break;
  }
  run.total_time = run.executed.empty() ? 0.0 : run.executed.back().t_end();
  return run;
}

// Time at which the executed motion reaches s (bisection on the piece's own at()).
double time_at(const PlannedPiece& p, double s) {
  double lo = p.t0, hi = p.t_end();
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (p.at(mid).s < s ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// The executed motion at time t (at rest between pieces).
PathState motion_at(const StreamedRun& run, double t) {
  const PlannedPiece* last = &run.executed.front();
  for (const PlannedPiece& p : run.executed)
    if (p.t0 <= t) last = &p;
  return last->at(std::min(t, last->t_end()));
}

struct Measured {
  double worst_speed_ratio = 0.0;  // max v / limit
  double worst_accel = 0.0, worst_jerk = 0.0;
};

// Samples the executed motion densely; checks continuity between pieces.
Measured check_motion(const StreamedRun& run, const Limits& lim, double t_from = 0.0, LookaheadLimits l = limits) {
  Measured m;
  const double eps_v = 1e-7 * l.v_max;
  std::size_t stretch = 0, point = 0;
  for (std::size_t k = 0; k < run.executed.size(); ++k) {
    const PlannedPiece& p = run.executed[k];
    if (k > 0) {
      const PlannedPiece& q = run.executed[k - 1];
      // Back to back, or a pause at rest (a hold) in between.
      if (q.profile.end_speed() == 0.0) EXPECT_GE(p.t0, q.t_end() - 1e-9) << "piece " << k;
      else EXPECT_NEAR(p.t0, q.t_end(), 1e-9) << "piece " << k;
      EXPECT_NEAR(p.s0, q.s_end(), 1e-9) << "piece " << k;
      EXPECT_NEAR(p.profile.start_speed(), q.profile.end_speed(), 1e-7) << "piece " << k;
    }
    EXPECT_NEAR(p.profile.at(0.0).a, 0.0, 1e-9);
    EXPECT_NEAR(p.profile.end_state().a, 0.0, 1e-6);
    const int n = 64;
    for (int i = 0; i <= n; ++i) {
      const double t = p.t0 + p.profile.duration() * i / n;
      const PathState x = p.at(t);
      m.worst_accel = std::max(m.worst_accel, std::abs(x.a));
      m.worst_jerk = std::max(m.worst_jerk, std::abs(x.j));
      if (t < t_from) continue;
      while (stretch + 1 < lim.stretches.size() && lim.stretches[stretch].b <= x.s) ++stretch;
      while (stretch > 0 && lim.stretches[stretch].a > x.s) --stretch;
      const double cap = lim.stretches[stretch].v;
      m.worst_speed_ratio = std::max(m.worst_speed_ratio, x.v / cap);
      EXPECT_LE(x.v, cap + eps_v) << "at s = " << x.s << ", t = " << t;
    }
    // Junction limits, at the exact instant the motion passes them.
    while (point < lim.points.size() && lim.points[point].first < p.s0) ++point;
    for (std::size_t j = point; j < lim.points.size() && lim.points[j].first <= p.s_end(); ++j) {
      const double t = time_at(p, lim.points[j].first);
      if (t < t_from) continue;
      const double v = p.at(t).v;
      // The place of the junction is known to the rounding of path lengths there (far along
      // the path, ~1e-10 mm): allow what the speed can change over a few of those.
      const double s_j = lim.points[j].first, d = 4.0 * (std::nextafter(s_j, inf) - s_j);
      const double eps_place = 2.0 * std::cbrt(l.j_max * d * d) + std::sqrt(2.0 * l.a_max * d);
      EXPECT_LE(v, lim.points[j].second + eps_v + eps_place + 1e-6) << "junction at s = " << s_j;
      if (lim.points[j].second > 0) m.worst_speed_ratio = std::max(m.worst_speed_ratio, v / lim.points[j].second);
    }
  }
  EXPECT_LE(m.worst_accel, l.a_max * (1 + 1e-9));
  EXPECT_LE(m.worst_jerk, l.j_max * (1 + 1e-12));
  return m;
}

void expect_reaches_end_at_rest(const StreamedRun& run, const Limits& lim) {
  ASSERT_FALSE(run.executed.empty());
  EXPECT_NEAR(run.executed.back().s_end(), lim.end, 1e-6);
  EXPECT_EQ(run.executed.back().profile.end_speed(), 0.0);
  EXPECT_EQ(run.not_stoppable, 0);
  EXPECT_EQ(run.failed_plans, 0);
}

double report_ratio(const char* name, const StreamedRun& run, const Limits& lim) {
  const double bound = lower_bound_time(lim, limits.a_max, 2000.0);
  const double ratio = run.total_time / bound;
  std::printf("%s: time %.6f s, lower bound %.6f s, ratio %.4f, %zu pieces\n", name, run.total_time, bound, ratio,
              run.executed.size());
  testing::Test::RecordProperty(std::string(name) + "_time_ratio", std::to_string(ratio));
  return ratio;
}

// Streams the path, checks the motion against every limit, that it ends at rest at the end of
// the path, how close it comes to the feed, and its time against the lower bound.
StreamedRun expect_time_optimal(const char* name, const std::vector<PathSegment>& segs, double min_speed_ratio) {
  const StreamedRun run = stream(segs);
  const Limits lim = read_limits(segs, 1.0, limits.v_max);
  expect_reaches_end_at_rest(run, lim);
  const Measured m = check_motion(run, lim);
  EXPECT_GT(m.worst_speed_ratio, min_speed_ratio);
  EXPECT_LT(report_ratio(name, run, lim), 1.15);
  return run;
}

TEST(LookaheadPlanner, LongLineAtFullFeed) {
  const StreamedRun run = expect_time_optimal("long line", {{500.0, 250.0, {}, 0.0}}, 1 - 1e-9);
  // Closed forms: rest to rest with both limits reached, and the bound's L/v + v/a.
  EXPECT_NEAR(run.total_time, 500.0 / 250 + 250.0 / 2000 + 2000.0 / 50000, 1e-9);
  EXPECT_NEAR(lower_bound_time(read_limits({{500.0, 250.0, {}, 0.0}}, 1.0, 250.0), limits.a_max, 2000.0),
              500.0 / 250 + 250.0 / 2000, 1e-9);
}

// Junction limit of a corner with deviation angle phi: the centripetal speed of an arc of
// deviation delta tangent to both lines.
double junction_limit(double phi, double delta) {
  const double half = std::sin(0.5 * (M_PI - phi));
  return phi <= 0 ? inf : std::sqrt(limits.a_max * delta * half / (1 - half));
}

TEST(LookaheadPlanner, ChainOfShortNearlyCollinearSegmentsReachesFeed) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> angle(0.0, 3.0 * M_PI / 180.0);
  std::vector<PathSegment> segs(10000, PathSegment{0.01, 250.0, {}, 0.0});
  for (std::size_t i = 0; i + 1 < segs.size(); ++i) segs[i].junction_v_max = junction_limit(angle(rng), 0.01);
  expect_time_optimal("10000 x 0.01 mm chain", segs, 0.95);
}

TEST(LookaheadPlanner, StopAndGo) {
  std::vector<PathSegment> segs;
  const double lengths[] = {60, 80, 45, 100, 70, 55, 90, 65};
  for (int i = 0; i < 8; ++i) segs.push_back({lengths[i], i % 3 == 2 ? 120.0 : 200.0, {}, i % 2 ? 0.0 : 60.0});
  const StreamedRun run = expect_time_optimal("stop and go", segs, 0.99);
  // Every exact stop is met at rest.
  for (const auto& [s, v] : read_limits(segs, 1.0, limits.v_max).points)
    if (v == 0.0)
      for (const PlannedPiece& p : run.executed)
        if (p.s0 < s && s < p.s_end()) ADD_FAILURE() << "a piece runs through the stop at " << s;
}

// A curve's limits over its arc-length table intervals: chord error (1 kHz, d = 5 um) and
// centripetal, for a curvature bump, as piecewise-constant intervals of 0.25 mm.
PathSegment curve_like_dip(double length, double bump_at, double k_peak, double width) {
  PathSegment seg{length, 250.0, {}, 0.0};
  const double d = 0.005, T = 0.001, step = 0.25;
  auto limit_at = [&](double s) {
    const double k = 1e-3 + k_peak * std::exp(-std::pow((s - bump_at) / width, 2));
    return std::min(2 * std::sqrt(d * (2 / k - d)) / T, std::sqrt(limits.a_max / k));
  };
  for (double s = step; s <= length + 1e-9; s += step) {
    double v = inf;  // the interval's limit is the lowest over it
    for (int i = 0; i <= 8; ++i) v = std::min(v, limit_at(s - step + step * i / 8));
    seg.limits.push_back({std::min(s, length), v});
  }
  return seg;
}

TEST(LookaheadPlanner, CurveLikeSpeedDip) {
  expect_time_optimal("curve-like dip", {curve_like_dip(200.0, 100.0, 0.5, 4.0)}, 0.9);
}

// Segments of 0.01 to 10 mm, feeds of 20 to 320 mm/s, junction limits from exact stops to
// above the feed, and limits inside segments from 5 mm/s up.
std::vector<PathSegment> random_path(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<PathSegment> segs;
  const int count = 5 + static_cast<int>(60 * u(rng));
  for (int i = 0; i < count; ++i) {
    PathSegment seg{std::pow(10.0, -2.0 + 3.0 * u(rng)), 20.0 + 300.0 * u(rng), {}, 300.0 * u(rng)};
    if (u(rng) < 0.2) seg.junction_v_max = 0.0;
    if (u(rng) < 0.5) {
      const int parts = 1 + static_cast<int>(6 * u(rng));
      for (int p = 1; p <= parts; ++p) seg.limits.push_back({seg.length * p / parts, 5.0 + 300.0 * u(rng)});
    }
    segs.push_back(seg);
  }
  return segs;
}

TEST(LookaheadPlanner, RandomPathsNeverBreakALimit) {
  std::mt19937 rng(99);
  for (int trial = 0; trial < 20; ++trial) {
    const std::vector<PathSegment> segs = random_path(rng);
    const StreamedRun run = stream(segs);
    const Limits lim = read_limits(segs, 1.0, limits.v_max);
    expect_reaches_end_at_rest(run, lim);
    check_motion(run, lim);
    if (HasFailure()) {
      ADD_FAILURE() << "trial " << trial;
      return;
    }
  }
}

// `count` operator actions at random times up to gap_s apart: override changes between 0 and
// 200 % (now and then 0), and holds with their resumes up to hold_s later; then back to 100 %.
// Each action the planner refuses counts in `refused`.
std::vector<std::pair<double, Event>> random_actions(std::mt19937& rng, int count, double gap_s, double hold_s,
                                                     int& refused) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<std::pair<double, Event>> events;
  double t = 0.0;
  for (int e = 0; e < count; ++e) {
    t += gap_s * u(rng);
    if (u(rng) < 0.7) {
      const double factor = u(rng) < 0.1 ? 0.0 : 2.0 * u(rng);
      events.push_back({t, [factor, &refused](LookaheadPlanner& p, double now) { refused += !p.set_override(factor, now); }});
    } else {
      events.push_back({t, [&refused](LookaheadPlanner& p, double now) { refused += !p.hold(now); }});
      t += hold_s * u(rng);
      events.push_back({t, [&refused](LookaheadPlanner& p, double now) { refused += !p.resume(now); }});
    }
  }
  events.push_back({t + 0.01, [&refused](LookaheadPlanner& p, double now) { refused += !p.set_override(1.0, now); }});
  return events;
}

// Operator actions at random times on random paths: override changes between 0 and 200 %, and
// holds with their resumes. The path limits that do not scale with the override hold
// throughout, the path is completed, and no action is refused.
TEST(LookaheadPlanner, RandomOperatorActionsNeverBreakALimit) {
  std::mt19937 rng(123);
  for (int trial = 0; trial < 20; ++trial) {
    const std::vector<PathSegment> segs = random_path(rng);
    int refused = 0;
    const std::vector<std::pair<double, Event>> events = random_actions(rng, 6, 0.3, 0.2, refused);
    const StreamedRun run = stream(segs, events);
    const Limits lim = read_limits(segs, 2.0, limits.v_max);
    expect_reaches_end_at_rest(run, lim);
    EXPECT_EQ(refused, 0);
    check_motion(run, lim);
    if (HasFailure()) {
      ADD_FAILURE() << "trial " << trial;
      return;
    }
  }
}

TEST(LookaheadPlanner, FeedOverrideChangesSpeedWithinLimits) {
  const std::vector<PathSegment> segs{{300.0, 200.0, {}, 0.0}};
  const double t_down = 0.4, t_up = 0.9;
  const StreamedRun run = stream(segs, {{t_down, [](LookaheadPlanner& p, double now) { p.set_override(0.5, now); }},
                                {t_up, [](LookaheadPlanner& p, double now) { p.set_override(2.0, now); }}});
  const Limits hard = read_limits(segs, 2.0, limits.v_max);  // 2 x 200 is above the machine's 250
  expect_reaches_end_at_rest(run, hard);
  check_motion(run, hard);
  // Slowed to 100 as fast as the limits allow: the release, then one ramp from 200 to 100.
  const double settle = limits.a_max / limits.j_max + (100.0 / limits.a_max + limits.a_max / limits.j_max) + 0.004;
  double v_low = inf, v_high = 0.0;
  for (const PlannedPiece& p : run.executed)
    for (int i = 0; i <= 50; ++i) {
      const double t = p.t0 + p.profile.duration() * i / 50;
      const double v = p.at(t).v;
      if (t > t_down + settle && t < t_up) {
        EXPECT_LE(v, 100.0 + 1e-6) << "t = " << t;
        v_low = std::min(v_low, v);
      }
      if (t > t_up) v_high = std::max(v_high, v);
    }
  EXPECT_NEAR(v_low, 100.0, 1e-6);
  EXPECT_NEAR(v_high, 250.0, 1e-6);  // 200 % of 200 is capped by the machine
}

TEST(LookaheadPlanner, FeedHoldStopsAlongThePathAndResumes) {
  const std::vector<PathSegment> segs{{150.0, 250.0, {}, 0.0}, {150.0, 250.0, {}, 0.0}};
  const double t_hold = 0.5, t_resume = 1.2;
  double s_at_hold = 0.0, v_at_hold = 0.0;
  const StreamedRun run = stream(segs, {{t_hold, [&](LookaheadPlanner& p, double now) {
                                   s_at_hold = p.at(now).s;
                                   v_at_hold = p.at(now).v;
                                   p.hold(now);
                                 }},
                                {t_resume, [](LookaheadPlanner& p, double now) { p.resume(now); }}});
  const Limits lim = read_limits(segs, 1.0, limits.v_max);
  expect_reaches_end_at_rest(run, lim);
  check_motion(run, lim);
  // At rest from one stopping ramp after the hold until the resume, at most one stopping ramp
  // (plus the release of the acceleration) past where the hold came.
  const double stop_time = v_at_hold / limits.a_max + 2 * limits.a_max / limits.j_max;
  const double stop_length = SCurveProfile::ramp_length(v_at_hold, 0.0, limits.a_max, limits.j_max) +
                             v_at_hold * limits.a_max / limits.j_max;
  for (double t = t_hold + stop_time; t < t_resume; t += 0.01) {
    const PathState x = motion_at(run, t);
    EXPECT_EQ(x.v, 0.0) << "t = " << t;
    EXPECT_LE(x.s, s_at_hold + stop_length) << "t = " << t;
    EXPECT_GT(x.s, s_at_hold);
  }
  EXPECT_GT(v_at_hold, 200.0);
  EXPECT_GT(run.total_time, t_resume);
}

TEST(LookaheadPlanner, AbortStopsFastAndDropsThePath) {
  const std::vector<PathSegment> segs{{400.0, 250.0, {}, 0.0}};
  double s_at_abort = 0.0, v_at_abort = 0.0;
  const StreamedRun run = stream(segs, {{0.6, [&](LookaheadPlanner& p, double now) {
                                   s_at_abort = p.at(now).s;
                                   v_at_abort = p.at(now).v;
                                   p.abort(now);
                                 }}});
  ASSERT_FALSE(run.executed.empty());
  const double end = run.executed.back().s_end();
  EXPECT_EQ(run.executed.back().profile.end_speed(), 0.0);
  EXPECT_LT(end, 400.0);
  EXPECT_NEAR(end, s_at_abort + SCurveProfile::ramp_length(v_at_abort, 0.0, limits.a_max, limits.j_max), 1e-6);
  check_motion(run, read_limits(segs, 1.0, limits.v_max));
}

TEST(LookaheadPlanner, RejectsBadSegments) {
  LookaheadPlanner p(limits);
  EXPECT_THROW(p.append({0.0, 100.0, {}, 0.0}), std::invalid_argument);
  EXPECT_THROW(p.append({1.0, -1.0, {}, 0.0}), std::invalid_argument);
  EXPECT_THROW(p.append({1.0, 100.0, {{0.5, 10.0}}, 0.0}), std::invalid_argument);  // limits end early
  EXPECT_THROW(p.append({1.0, 100.0, {{0.5, 10.0}, {0.4, 10.0}, {1.0, 5.0}}, 0.0}), std::invalid_argument);
  EXPECT_THROW(p.set_override(2.5, 0.0), std::invalid_argument);
  EXPECT_THROW(LookaheadPlanner({0.0, 1.0, 1.0}), std::invalid_argument);
}

// A limit that changes slowly over long stretches (a curve whose curvature grows and shrinks
// gently), down and then up, over 0.5 mm intervals: followed closely, not in coarse steps.
TEST(LookaheadPlanner, SlowlyVaryingLimit) {
  PathSegment seg{500.0, 250.0, {}, 0.0};
  for (int k = 1; k <= 1000; ++k) {
    const double s = 0.5 * k;
    seg.limits.push_back({s, s < 50 ? 250.0 : s < 250 ? 250.0 - (s - 50) : s < 300 ? 50.0 : 50.0 + 0.8 * (s - 300)});
  }
  expect_time_optimal("slowly varying limit", {seg}, 0.99);
}

// Gentler still and longer: 250 down to 150 mm/s over 400 mm and back up, in 0.5 mm intervals.
// Every anchor is at zero acceleration, so the plan follows such a slope in steps; how far that
// is from the bound is reported. Close anchors descend more slowly than far ones, and 22 of
// its re-plans used to be refused where a new plan came out slower than the old at the origin.
TEST(LookaheadPlanner, LongGentleRampLimit) {
  PathSegment seg{900.0, 250.0, {}, 0.0};
  for (int k = 1; k <= 1800; ++k) {
    const double s = 0.5 * k;
    seg.limits.push_back({s, s < 50 ? 250.0 : s < 450 ? 250.0 - 0.25 * (s - 50) : 150.0 + 0.25 * (s - 450)});
  }
  expect_time_optimal("long gentle ramp limit", {seg}, 0.99);
}

// Found by recording the calls PathPlanner made in the 1M-line CAM benchmark up to its first
// failed re-plan (301 s of plan time, 4.1 m along the path): a short move into an exact stop,
// re-planned while it ramps up, is cut at its peak, and from there only the ramp down to the
// stop fits. What is left of the path is a difference of path lengths of some metres, which
// rounds by ~1e-12 mm, more than the profile's rounding slack over a fraction of a millimetre.
TEST(LookaheadPlanner, ReplanAtThePeakOfAShortMoveIntoAStopFarAlongThePath) {
  const LookaheadLimits cam{250.0, 1500.0, 50000.0};  // the CAM benchmark's machine
  for (int i = 0; i < 100; ++i) {
    const double s_start = 4000.0 + 37.1 * i, length = 0.3 + 0.001 * (i % 97);
    LookaheadPlanner planner(cam, s_start);
    planner.append({length, 20.0, {}, 0.0});  // an exact stop at its end
    planner.append({3.0, 20.0, {}, 0.0});
    ASSERT_TRUE(planner.plan(0.0));
    const SCurveProfile move = planner.pieces().front().profile;
    ASSERT_LT(move.peak_speed(), 20.0);  // up to a peak below the feed and straight down
    bool ok = false;
    EXPECT_NO_THROW(ok = planner.plan(0.25 * move.duration())) << "s_start " << s_start << ", length " << length;
    EXPECT_TRUE(ok) << "s_start " << s_start << ", length " << length;
    // Still at rest at the stop.
    bool stops = false;
    for (const PlannedPiece& p : planner.pieces())
      stops |= std::abs(p.s_end() - (s_start + length)) < 1e-9 && p.profile.end_speed() == 0.0;
    EXPECT_TRUE(stops) << "s_start " << s_start << ", length " << length;
    if (HasFailure()) return;
  }
}

// Segments of 0.01 to 10 mm (log-uniform), feeds up to the machine's, junctions from exact
// stops to unlimited, limits inside segments.
std::vector<PathSegment> random_long_path(std::mt19937& rng, int count, double v_max) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<PathSegment> segs;
  for (int i = 0; i < count; ++i) {
    PathSegment seg{std::pow(10.0, -2.0 + 3.0 * u(rng)), v_max * (0.05 + u(rng)), {}, v_max * 1.2 * u(rng)};
    if (u(rng) < 0.15) seg.junction_v_max = 0.0;
    if (u(rng) < 0.1) seg.junction_v_max = inf;
    if (u(rng) < 0.4) {
      const int parts = 1 + static_cast<int>(5 * u(rng));
      for (int p = 1; p <= parts; ++p) seg.limits.push_back({seg.length * p / parts, v_max * (0.02 + u(rng))});
    }
    segs.push_back(seg);
  }
  return segs;
}

// Long streams far along the path (where path lengths keep fewer digits for a short stretch),
// with random limits, segments and operator actions, re-planned every 4 ms: no re-plan or action
// fails, every plan can stop within the known path (stream() counts it), the plans checked
// keep every limit, and so does the motion that ran.
TEST(LookaheadPlanner, LongStreamsFarAlongThePathNeverFailAReplan) {
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int replans = 0;
  for (int trial = 0; trial < 10; ++trial) {
    const double s_start = std::pow(10.0, 3.0 + 3.0 * u(rng));
    const LookaheadLimits lim{50.0 + 350.0 * u(rng), 500.0 + 4500.0 * u(rng), 1e4 + 2e5 * u(rng)};
    const std::vector<PathSegment> segs = random_long_path(rng, 300, lim.v_max);
    int refused_actions = 0;
    const std::vector<std::pair<double, Event>> events = random_actions(rng, 12, 0.5, 0.3, refused_actions);
    const Limits hard = read_limits(segs, 2.0, lim.v_max, s_start);
    // Every 50th plan is checked whole, from its running piece to its stop.
    const PlanCheck check_plan = [&](const LookaheadPlanner& planner, double) {
      if (++replans % 50 != 0 || planner.pieces().empty()) return;
      StreamedRun plan;
      plan.executed.assign(planner.pieces().begin(), planner.pieces().end());
      check_motion(plan, hard, 0.0, lim);
    };
    const StreamedRun run = stream(segs, events, 0.004, lim, s_start, check_plan);
    expect_reaches_end_at_rest(run, hard);
    EXPECT_EQ(refused_actions, 0);
    check_motion(run, hard, 0.0, lim);
    if (HasFailure()) {
      ADD_FAILURE() << "trial " << trial << ", s_start " << s_start;
      return;
    }
  }
  std::printf("%d re-plans\n", replans);
}

}  // namespace
}  // namespace nurbsd::planner
