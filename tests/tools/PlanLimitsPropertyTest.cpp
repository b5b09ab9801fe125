// Property: whatever program a user writes, on whatever machine and at whatever cycle rate the machine
// allows, the setpoints keep every limit (issue #13). Random programs (lines, arcs, helices, NURBS, G61
// / G64 with and without P, dense CAM runs with and without fitting; KRL with every $ORI_TYPE, both
// $CIRC_TYPEs, C_DIS, PTP between CP motions) on gantry-xyz, kr6r900 and ur5, at a random cycle rate
// from 33.3 Hz to 8 kHz, with random feed overrides, holds and aborts, planned in process as nurbs-plan
// plans them and measured by SetpointLimitMeter (finite differences of the setpoints). A program the
// machine refuses before motion (out of reach, a singularity, a turn on the spot) is counted, not failed:
// refusing is allowed, breaking a limit is not. On a failure the seed, the case and the program cut
// down to the fewest blocks that still fail are printed.
//
// NURBSD_LIMITS_CASES (default 24, the CI run) and NURBSD_LIMITS_SEED (default 1) choose the run;
// tools/plan-limits-soak runs many more and prints the table.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <unistd.h>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "SetpointLimitMeter.hpp"
#include "interp/ProgramError.hpp"
#include "interp/ProgramSource.hpp"
#include "planner/trajectory/PathError.hpp"
#include "tools/machine-file/MachineFile.hpp"
#include "tools/machine-file/ProgramTrajectory.hpp"

namespace nurbsd::test {
namespace {

using Rng = std::mt19937_64;

double uniform(Rng& rng, double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
int pick(Rng& rng, int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); }
bool chance(Rng& rng, double p) { return uniform(rng, 0.0, 1.0) < p; }

struct Action {
  enum class Kind { set_override, hold, resume, abort };
  Kind kind = Kind::set_override;
  double t = 0.0;
  double factor = 1.0;
};

struct Case {
  std::uint64_t seed = 0;
  std::string machine;  // gantry-xyz, kr6r900, ur5
  bool krl = false;
  std::vector<std::string> head, blocks, tail;
  double cycle_hz = 1000.0;
  double fit_tolerance_mm = -1.0;  // < 0: the machine file's
  std::vector<Action> actions;

  std::string program() const {
    std::string text;
    for (const auto* part : {&head, &blocks, &tail})
      for (const std::string& b : *part) text += b + "\n";
    return text;
  }
  std::string describe() const {
    std::string s = fmt::format("seed {}: {} {} at {:.3f} Hz, fit tolerance {}", seed, machine, krl ? "KRL" : "G-code",
                                cycle_hz, fit_tolerance_mm < 0 ? std::string("(machine's)") : fmt::format("{}", fit_tolerance_mm));
    for (const Action& a : actions) {
      const char* name[] = {"override", "hold", "resume", "abort"};
      s += fmt::format("; {} at {:.3f} s", name[int(a.kind)], a.t);
      if (a.kind == Action::Kind::set_override) s += fmt::format(" to {:.3f}", a.factor);
    }
    return s;
  }
};

// Program coordinates (G54 / $BASE) of the box each machine reaches with its tool pointing down.
struct Box {
  Eigen::Vector3d lo, hi;
  bool contains(const Eigen::Vector3d& p) const {
    return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
  }
};

Box box_of(const std::string& machine) {
  if (machine == "gantry-xyz") return {{-200, -200, -40}, {200, 200, 40}};
  if (machine == "kr6r900") return {{-100, -100, -60}, {100, 100, 60}};
  return {{-80, -80, -50}, {80, 80, 50}};  // ur5
}

std::string xyz(const Eigen::Vector3d& p) { return fmt::format("X{:.4f} Y{:.4f} Z{:.4f}", p.x(), p.y(), p.z()); }

Eigen::Vector3d random_point(Rng& rng, const Box& b) {
  return {uniform(rng, b.lo.x(), b.hi.x()), uniform(rng, b.lo.y(), b.hi.y()), uniform(rng, b.lo.z(), b.hi.z())};
}

// A point at a random distance (mostly long, sometimes very short) from p inside the box.
Eigen::Vector3d step_from(Rng& rng, const Eigen::Vector3d& p, const Box& b) {
  for (int i = 0; i < 20; ++i) {
    Eigen::Vector3d d(uniform(rng, -1, 1), uniform(rng, -1, 1), chance(rng, 0.5) ? 0.0 : uniform(rng, -0.5, 0.5));
    if (d.norm() < 1e-3) continue;
    const double length = chance(rng, 0.15) ? uniform(rng, 0.02, 1.0) : uniform(rng, 2.0, 150.0);
    const Eigen::Vector3d q = p + d.normalized() * length;
    if (b.contains(q)) return q;
  }
  return random_point(rng, b);
}

struct GcodeState {
  Eigen::Vector3d p;
  Box box;
};

void add_line(Rng& rng, GcodeState& s, std::vector<std::string>& out, const char* code) {
  s.p = step_from(rng, s.p, s.box);
  out.push_back(fmt::format("{} {}", code, xyz(s.p)));
}

// An XY arc (helix when z moves) from s.p: G2/G3 with I J from the start.
void add_arc(Rng& rng, GcodeState& s, std::vector<std::string>& out) {
  for (int i = 0; i < 20; ++i) {
    const double r = chance(rng, 0.2) ? uniform(rng, 0.5, 3.0) : uniform(rng, 3.0, 60.0);
    const double phi = uniform(rng, 0, 2 * M_PI);
    const Eigen::Vector3d c = s.p + r * Eigen::Vector3d(std::cos(phi), std::sin(phi), 0);
    const bool cw = chance(rng, 0.5);
    const double sweep = uniform(rng, 0.2, 2 * M_PI - 0.2) * (cw ? -1 : 1);
    const double a0 = std::atan2(s.p.y() - c.y(), s.p.x() - c.x());
    Eigen::Vector3d end = c + r * Eigen::Vector3d(std::cos(a0 + sweep), std::sin(a0 + sweep), 0);
    end.z() = s.p.z() + (chance(rng, 0.4) ? uniform(rng, -20, 20) : 0.0);
    // The whole circle inside the box, so the arc is.
    if (!s.box.contains(c + Eigen::Vector3d(r, r, end.z() - c.z())) || !s.box.contains(c - Eigen::Vector3d(r, r, c.z() - end.z())))
      continue;
    out.push_back(fmt::format("{} {} I{:.4f} J{:.4f}", cw ? "G2" : "G3", xyz(end), c.x() - s.p.x(), c.y() - s.p.y()));
    s.p = end;
    return;
  }
  add_line(rng, s, out, "G1");
}

// A Fanuc G06.2 NURBS from s.p: order 3 or 4, 4..7 control points near each other, random weights.
void add_nurbs(Rng& rng, GcodeState& s, std::vector<std::string>& out) {
  const int order = chance(rng, 0.5) ? 3 : 4;
  const int n = order + pick(rng, 4);
  std::vector<Eigen::Vector3d> cp{s.p};
  for (int i = 1; i < n; ++i) {
    Eigen::Vector3d q = cp.back() + Eigen::Vector3d(uniform(rng, -40, 40), uniform(rng, -40, 40), uniform(rng, -5, 5));
    q = q.cwiseMax(s.box.lo).cwiseMin(s.box.hi);
    cp.push_back(q);
  }
  std::vector<double> knots(std::size_t(n + order), 0.0);
  std::vector<double> inner;
  for (int i = 0; i < n - order; ++i) inner.push_back(uniform(rng, 0.05, 0.95));
  std::sort(inner.begin(), inner.end());
  for (std::size_t i = 0; i < inner.size(); ++i) knots[std::size_t(order) + i] = inner[i];
  for (int i = 0; i < order; ++i) knots[std::size_t(n + i)] = 1.0;
  for (int i = 0; i < n; ++i)
    out.push_back(fmt::format("{}K{:.4f} {} R{:.3f}", i == 0 ? fmt::format("G06.2 P{} ", order) : std::string(),
                              knots[std::size_t(i)], xyz(cp[std::size_t(i)]), i == 0 || i == n - 1 ? 1.0 : uniform(rng, 0.5, 2.0)));
  for (int i = 0; i < order; ++i) out.push_back(fmt::format("K{:.4f}", knots[std::size_t(n + i)]));
  s.p = cp.back();
}

// CAM output: a run of short G1 chords along a circle, rounded to 1e-3 mm as CAM posts write them.
void add_cam_run(Rng& rng, GcodeState& s, std::vector<std::string>& out) {
  const double r = uniform(rng, 5, 50), chord = uniform(rng, 0.05, 0.5);
  const double phi = uniform(rng, 0, 2 * M_PI);
  const Eigen::Vector3d c = s.p + r * Eigen::Vector3d(std::cos(phi), std::sin(phi), 0);
  if (!s.box.contains(c + Eigen::Vector3d(r, r, 0)) || !s.box.contains(c - Eigen::Vector3d(r, r, 0))) return add_line(rng, s, out, "G1");
  const double a0 = std::atan2(s.p.y() - c.y(), s.p.x() - c.x()), da = chord / r * (chance(rng, 0.5) ? 1 : -1);
  const int count = 20 + pick(rng, 60);
  for (int i = 1; i <= count; ++i) {
    Eigen::Vector3d q = c + r * Eigen::Vector3d(std::cos(a0 + i * da), std::sin(a0 + i * da), 0);
    q.z() = s.p.z();
    q = (q * 1000.0).array().round() / 1000.0;
    out.push_back(fmt::format("G1 X{:.3f} Y{:.3f} Z{:.3f}", q.x(), q.y(), q.z()));
    if (i == count) s.p = q;
  }
}

void gcode_program(Rng& rng, Case& c) {
  GcodeState s{Eigen::Vector3d::Zero(), box_of(c.machine)};
  c.head = {"G21 G90 G17 G54 G64", fmt::format("G1 F{:.0f}", uniform(rng, 300, 15000))};
  const int moves = 3 + pick(rng, 8);
  for (int m = 0; m < moves; ++m) {
    const int kind = pick(rng, 10);
    if (chance(rng, 0.25)) {
      const int mode = pick(rng, 3);
      c.blocks.push_back(mode == 0 ? "G61" : mode == 1 ? "G64" : fmt::format("G64 P{:.3f}", uniform(rng, 0.005, 0.5)));
    }
    if (chance(rng, 0.2)) c.blocks.push_back(fmt::format("F{:.0f}", uniform(rng, 300, 15000)));
    if (kind <= 3) add_line(rng, s, c.blocks, "G1");
    else if (kind == 4) add_line(rng, s, c.blocks, "G0");
    else if (kind <= 6) add_arc(rng, s, c.blocks);
    else if (kind == 7) add_nurbs(rng, s, c.blocks);
    else if (kind == 8) add_cam_run(rng, s, c.blocks);
    else if (chance(rng, 0.5)) c.blocks.push_back("G4 P0.05");
    else add_line(rng, s, c.blocks, "G1");
    // After G0 or a NURBS the motion mode is theirs: give the next move its own.
    if (kind == 4 || kind == 7) c.blocks.push_back("G1");
  }
  c.tail = {"M2"};
}

std::string krl_pose(const Eigen::Vector3d& p, double a, double b, double cc) {
  return fmt::format("{{X {:.4f}, Y {:.4f}, Z {:.4f}, A {:.3f}, B {:.3f}, C {:.3f}}}", p.x(), p.y(), p.z(), a, b, cc);
}

void krl_program(Rng& rng, Case& c) {
  const Box box = box_of(c.machine);
  const Eigen::Vector3d base = c.machine == "kr6r900" ? Eigen::Vector3d(500, 0, 250) : Eigen::Vector3d(400, 0, 400);
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  c.head = {"DEF prop()", fmt::format("  $BASE = {{X {}, Y {}, Z {}, A 0, B 0, C 0}}", base.x(), base.y(), base.z()),
            "  PTP " + krl_pose(p, 0, 90, 0), fmt::format("  $VEL.CP = {:.3f}", uniform(rng, 0.02, 0.25)),
            fmt::format("  $APO.CDIS = {:.3f}", uniform(rng, 0.1, 5.0))};
  const char* ori[] = {"#CONSTANT", "#VAR", "#Z_POSE", "#Z_POSE_NO_SPIN", "#X_TANGENT_POSE", "#FIXED_ORIENT", "#FULL_POSE"};
  const int moves = 3 + pick(rng, 7);
  for (int m = 0; m < moves; ++m) {
    if (chance(rng, 0.4)) c.blocks.push_back(std::string("  $ORI_TYPE = ") + ori[pick(rng, 7)]);
    if (chance(rng, 0.3)) c.blocks.push_back(std::string("  $CIRC_TYPE = ") + (chance(rng, 0.5) ? "#BASE" : "#PATH"));
    if (chance(rng, 0.2)) c.blocks.push_back(fmt::format("  $VEL.CP = {:.3f}", uniform(rng, 0.02, 0.25)));
    const double a = uniform(rng, -40, 40), b = uniform(rng, 60, 90), cc = uniform(rng, -20, 20);
    const char* approx = chance(rng, 0.5) ? " C_DIS" : "";
    const int kind = pick(rng, 6);
    if (kind <= 2) {
      p = step_from(rng, p, box);
      c.blocks.push_back("  LIN " + krl_pose(p, a, b, cc) + approx);
    } else if (kind <= 4) {
      // Through aux to the end on one circle.
      const double r = uniform(rng, 5, 50), phi = uniform(rng, 0, 2 * M_PI), sweep = uniform(rng, 0.3, 3.0) * (chance(rng, 0.5) ? 1 : -1);
      const Eigen::Vector3d ctr = p + r * Eigen::Vector3d(std::cos(phi), std::sin(phi), 0);
      const double a0 = std::atan2(p.y() - ctr.y(), p.x() - ctr.x());
      const Eigen::Vector3d aux = ctr + r * Eigen::Vector3d(std::cos(a0 + sweep / 2), std::sin(a0 + sweep / 2), 0);
      const Eigen::Vector3d end = ctr + r * Eigen::Vector3d(std::cos(a0 + sweep), std::sin(a0 + sweep), 0);
      if (!box.contains(aux) || !box.contains(end)) continue;
      c.blocks.push_back(fmt::format("  CIRC {{X {:.4f}, Y {:.4f}, Z {:.4f}}}, {}{}", aux.x(), aux.y(), aux.z(),
                                     krl_pose(end, a, b, cc), approx));
      p = end;
    } else if (chance(rng, 0.7)) {
      p = step_from(rng, p, box);
      c.blocks.push_back("  PTP " + krl_pose(p, a, b, cc));
    } else {
      c.blocks.push_back("  WAIT SEC 0.05");
    }
  }
  c.tail = {"END"};
}

Case random_case(std::uint64_t seed) {
  Rng rng(seed);
  Case c;
  c.seed = seed;
  const char* machines[] = {"gantry-xyz", "kr6r900", "ur5"};
  c.machine = machines[pick(rng, 3)];
  c.krl = c.machine != "gantry-xyz" && chance(rng, 0.5);
  c.cycle_hz = std::exp(uniform(rng, std::log(33.3), std::log(8000.0)));
  if (chance(rng, 0.5)) c.fit_tolerance_mm = chance(rng, 0.5) ? 0.0 : uniform(rng, 0.001, 0.05);
  if (c.krl) krl_program(rng, c);
  else gcode_program(rng, c);
  if (chance(rng, 0.3)) c.actions.push_back({Action::Kind::set_override, uniform(rng, 0, 1.5), uniform(rng, 0, 2)});
  if (chance(rng, 0.15)) c.actions.push_back({Action::Kind::set_override, uniform(rng, 0, 1.5), uniform(rng, 0.1, 2)});
  if (chance(rng, 0.2)) {
    const double t = uniform(rng, 0, 1.5);
    c.actions.push_back({Action::Kind::hold, t, 1});
    c.actions.push_back({Action::Kind::resume, t + uniform(rng, 0.01, 0.5), 1});
  }
  if (chance(rng, 0.1)) c.actions.push_back({Action::Kind::abort, uniform(rng, 0, 2), 1});
  std::stable_sort(c.actions.begin(), c.actions.end(), [](const Action& a, const Action& b) { return a.t < b.t; });
  return c;
}

// machines/ur5.toml gives the arm's kinematics only: planned here with the KR6's path limits but a
// gentler path acceleration (its joints are slower), written beside the test with the URDF's full path.
std::string ur5_machine_file() {
  const std::string dir = NURBSD_MACHINES_DIR;
  std::ifstream in(dir + "/ur5.toml");
  std::stringstream text;
  text << in.rdbuf();
  std::string toml = text.str();
  const std::string urdf = "urdf = \"ur5.urdf\"";
  toml.replace(toml.find(urdf), urdf.size(), "urdf = \"" + dir + "/ur5.urdf\"");
  toml += "\n[cycle]\nhz = 1000\n\n[path]\ntolerance_mm = 0.01\nmax_feed_mm_s = 250\nmax_accel_mm_s2 = 300\n"
          "max_jerk_mm_s3 = 20000\nstart_mm = [0, 0, 0]\n";
  const auto path = std::filesystem::temp_directory_path() / ("nurbsd-limits-ur5-" + std::to_string(getpid()) + ".toml");
  std::ofstream(path) << toml;
  return path.string();
}

// A fresh copy per case (a machine description owns its kinematics), with the case's cycle and fitting.
machine::MachineFile machine_file(const std::string& name) {
  static const std::string ur5 = ur5_machine_file();
  return machine::load_machine_file(name == "ur5" ? ur5 : std::string(NURBSD_MACHINES_DIR) + "/" + name + ".toml");
}

enum class Outcome { kept, refused, invalid, failed };

struct Result {
  Outcome outcome = Outcome::kept;
  std::string what;  // why refused, invalid or failed
  std::map<std::string, plan::LimitReading> readings;
  std::size_t cycles = 0;
};

Result run(const Case& c) {
  Result res;
  machine::MachineFile m = machine_file(c.machine);
  m.cycle_hz = c.cycle_hz;
  m.limits.cycle_s = 1.0 / c.cycle_hz;
  if (c.fit_tolerance_mm >= 0.0) m.fit.tolerance_mm = c.fit_tolerance_mm;
  const std::string name = c.krl ? "prop.src" : "prop.ngc";
  const std::string text = c.program();
  {
    std::istringstream in(text);
    const interp::ProgramCheck check = interp::check_program_file(in, name, m.interpreter);
    if (!check.ok()) return {Outcome::invalid, check.error->what(), {}, 0};
  }
  try {
    std::istringstream in(text);
    // As nurbs-plan plans it: the one pipeline.
    machine::ProgramTrajectory motion(in, name, m, machine::ProgramTrajectory::machine_start(m));
    planner::Trajectory& trajectory = motion.trajectory();
    plan::SetpointLimitMeter meter(m.kinematics, m.limits);
    planner::PathSetpoint sp;
    std::size_t next_action = 0;
    // Far more than any of these programs needs at 33 Hz (a few seconds at full feed, and as many
    // times longer as the slowest override makes it: 147 s for 292 mm on the KR6 at 1 %, seed
    // 20261354): a plan that never ends fails.
    double slowest = 1.0;
    for (const Action& a : c.actions)
      if (a.kind == Action::Kind::set_override && a.factor > 0.0) slowest = std::min(slowest, a.factor);
    const std::size_t max_cycles = static_cast<std::size_t>(120.0 / slowest * c.cycle_hz);
    while (true) {
      for (; next_action < c.actions.size() && c.actions[next_action].t <= trajectory.time(); ++next_action) {
        const Action& a = c.actions[next_action];
        if (a.kind == Action::Kind::set_override) {
          if (trajectory.set_override(a.factor)) meter.set_override(a.factor);
        } else if (a.kind == Action::Kind::hold) {
          trajectory.hold();
        } else if (a.kind == Action::Kind::resume) {
          trajectory.resume();
        } else {
          trajectory.abort();
        }
      }
      if (next_action == c.actions.size() && trajectory.standing()) break;
      if (!trajectory.next(sp)) break;
      meter.add(sp);
      if (++res.cycles > max_cycles) return {Outcome::failed, "the plan does not end", meter.readings(), res.cycles};
    }
    res.readings = meter.readings();
    if (auto worst = meter.worst_exceeded(); worst != meter.readings().end()) {
      res.outcome = Outcome::failed;
      res.what = fmt::format("{} {:.6g} of its limit {:.6g} ({:.4f}) at line {}, t = {:.4f} s", worst->first,
                             worst->second.value, worst->second.limit, worst->second.ratio, worst->second.line, worst->second.t);
    }
  } catch (const interp::ProgramError& e) {
    return {Outcome::refused, e.what(), {}, 0};
  } catch (const planner::PathError& e) {
    return {Outcome::refused, e.what(), {}, 0};
  } catch (const std::exception& e) {
    return {Outcome::failed, std::string("threw: ") + e.what(), {}, 0};
  }
  return res;
}

// The fewest blocks (and actions) that still fail: blocks dropped one at a time while it does.
Case minimise(Case c) {
  for (bool shrunk = true; shrunk;) {
    shrunk = false;
    for (std::size_t i = c.blocks.size(); i-- > 0;) {
      Case smaller = c;
      smaller.blocks.erase(smaller.blocks.begin() + std::ptrdiff_t(i));
      if (run(smaller).outcome == Outcome::failed) c = std::move(smaller), shrunk = true;
    }
    for (std::size_t i = c.actions.size(); i-- > 0;) {
      Case smaller = c;
      smaller.actions.erase(smaller.actions.begin() + std::ptrdiff_t(i));
      if (run(smaller).outcome == Outcome::failed) c = std::move(smaller), shrunk = true;
    }
  }
  return c;
}

std::uint64_t env_or(const char* name, std::uint64_t fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::strtoull(v, nullptr, 10) : fallback;
}

TEST(PlanLimitsProperty, EverySetpointKeepsEveryLimit) {
  const std::uint64_t cases = env_or("NURBSD_LIMITS_CASES", 24), first = env_or("NURBSD_LIMITS_SEED", 1);
  std::map<std::string, std::pair<double, std::uint64_t>> worst;  // kind -> ratio, seed
  std::map<Outcome, std::size_t> count;
  std::size_t cycles = 0, failures = 0;
  std::string first_invalid;
  for (std::uint64_t seed = first; seed < first + cases; ++seed) {
    const Case c = random_case(seed);
    const Result r = run(c);
    ++count[r.outcome];
    cycles += r.cycles;
    if (r.outcome == Outcome::invalid && first_invalid.empty()) first_invalid = c.describe() + ": " + r.what + "\n" + c.program();
    for (const auto& [kind, reading] : r.readings)
      if (reading.ratio > worst[kind].first) worst[kind] = {reading.ratio, seed};
    if (r.outcome != Outcome::failed) continue;
    if (++failures > 5) {  // the first few, cut down, are enough to debug; the rest by seed
      std::printf("[ limits property ] also failed: %s: %s\n", c.describe().c_str(), r.what.c_str());
      continue;
    }
    const Case small = minimise(c);
    const Result again = run(small);
    ADD_FAILURE() << c.describe() << "\n  " << r.what << "\n  minimal (" << small.describe() << "): " << again.what
                  << "\n" << small.program();
  }
  std::printf("[ limits property ] %llu cases from seed %llu: %zu kept every limit, %zu refused before motion, %zu failed, "
              "%zu invalid; %zu setpoints\n",
              static_cast<unsigned long long>(cases), static_cast<unsigned long long>(first), count[Outcome::kept],
              count[Outcome::refused], count[Outcome::failed], count[Outcome::invalid], cycles);
  for (const auto& [kind, w] : worst)
    std::printf("  %-34s worst %.6f (seed %llu)\n", kind.c_str(), w.first, static_cast<unsigned long long>(w.second));
  // The generator writes valid programs: an invalid one is a bug here.
  EXPECT_TRUE(first_invalid.empty()) << first_invalid;
  // Most programs must plan, or the property says little.
  EXPECT_GE(count[Outcome::kept] + count[Outcome::failed], cases / 2);
}

}  // namespace
}  // namespace nurbsd::test
