// nurbs-plan: plans a G-code or KRL program offline with the machine's limits and writes the setpoints
// of every interpolation cycle (CSV), a summary (JSON) or a plot; --check only validates.
// --hold-at, --resume-at, --override-at and --abort-at replay operator actions at plan times; a program
// stop (M0, M1, M60, a tool change) stands until a --resume-at, and a cut waits for the spindle.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>

#include "OperatorSchedule.hpp"
#include "ProgressBar.hpp"
#include "SetpointCsv.hpp"
#include "SetpointLimitMeter.hpp"
#include "interp/ProgramCheck.hpp"
#include "planner/trajectory/PathError.hpp"
#include "tools/machine-file/MachineFile.hpp"
#include "tools/machine-file/OfflineMachineCodes.hpp"
#include "tools/machine-file/ProgramTrajectory.hpp"

namespace fs = std::filesystem;
using namespace nurbsd;

namespace {

struct Arguments {
  std::string program, machine, csv, plot;
  std::optional<double> cycle_hz, tolerance, max_feed, max_accel, max_jerk, fit_tolerance;
  bool json = false, check = false, no_joint_limits = false, motion_only = false, spindle_columns = false;
  std::vector<double> hold_at, resume_at, abort_at;
  std::vector<std::string> override_at;
};

plan::OperatorSchedule operator_schedule(const Arguments& a) {
  std::vector<plan::OperatorAction> actions;
  using Kind = plan::OperatorAction::Kind;
  for (double t : a.hold_at) actions.push_back({Kind::hold, t, 1.0});
  for (double t : a.resume_at) actions.push_back({Kind::resume, t, 1.0});
  for (double t : a.abort_at) actions.push_back({Kind::abort, t, 1.0});
  for (const std::string& o : a.override_at) actions.push_back(plan::parse_override_at(o));
  return plan::OperatorSchedule(std::move(actions));
}

struct Summary {
  std::size_t blocks = 0, moves = 0, cycles = 0, lines_fitted = 0, fitted_curves = 0;
  double length = 0.0, duration = 0.0, peak_feed = 0.0, chord_error = 0.0;
  std::vector<machine::ProgramWait> stops;  // each stop that waited, as it began
  std::map<std::string, plan::LimitReading> limits;  // worst measured ratio of each limit kind
  std::string exceeded;  // the worst limit kind the setpoints exceed, if any
};

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) out += fmt::format("\\u{:04x}", c);
    else out += c;
  }
  return out + '"';
}

void apply_overrides(const Arguments& a, machine::MachineFile& m) {
  if (a.cycle_hz) m.cycle_hz = *a.cycle_hz, m.limits.cycle_s = 1.0 / *a.cycle_hz;
  if (a.tolerance) m.limits.tolerance_mm = *a.tolerance;
  if (a.max_feed) m.limits.max_feed_mm_s = *a.max_feed;
  if (a.max_accel) m.limits.max_accel_mm_s2 = *a.max_accel;
  if (a.max_jerk) m.limits.max_jerk_mm_s3 = *a.max_jerk;
  if (a.fit_tolerance) m.fit.tolerance_mm = *a.fit_tolerance;
  if (const std::string err = planner::check_limits(m.limits); !err.empty())
    throw machine::MachineFileError("nurbs-plan: error: " + err);
}

// {"joint_a6 acceleration": {"ratio": 0.98, "line": 12, "t": 1.234}, ...}: the worst of each kind.
std::string limits_json(const std::map<std::string, plan::LimitReading>& limits) {
  std::string out = "{";
  for (const auto& [kind, r] : limits) {
    if (out.size() > 1) out += ", ";
    out += fmt::format("{}: {{\"ratio\": {:.6f}, \"line\": {}, \"t\": {:.6f}}}", json_string(kind), r.ratio, r.line, r.t);
  }
  return out + "}";
}

// The next setpoint; a path the machine cannot follow is reported at its program line.
bool next_setpoint(machine::ProgramTrajectory& motion, const std::string& program, planner::PathSetpoint& sp) {
  try {
    return motion.next(sp);
  } catch (const planner::PathError& e) {
    throw interp::ProgramError(interp::SourceLocation{std::make_shared<const std::string>(program), e.line(), 1},
                               e.what());
  }
}

// Plans the whole program, writing rows to csv (if any). Throws interp::ProgramError.
Summary plan(const Arguments& a, const machine::MachineFile& m, plan::OperatorSchedule& actions, std::ostream* csv) {
  std::ifstream in(a.program);
  machine::ProgramTrajectory motion(in, a.program, m, machine::ProgramTrajectory::machine_start(m),
                                    {.joint_limits = !a.no_joint_limits, .machine_codes = !a.motion_only});
  planner::Trajectory& trajectory = motion.trajectory();
  machine::OfflineMachineCodes codes(motion.stops(), m, false);
  std::vector<std::string> refused;
  std::optional<plan::SetpointCsv> rows;
  if (csv) rows.emplace(*csv, m.kinematics, a.spindle_columns), rows->write_header();
  plan::SetpointLimitMeter meter(m.kinematics, m.limits);
  double override_factor = 1.0;
  plan::ProgressBar progress(fs::file_size(a.program));
  Summary s;
  planner::PathSetpoint sp;
  const auto program_resume = [&] { return codes.runner().resume(trajectory.planner(), trajectory.time()); };
  std::uint64_t told = 0;
  while (true) {
    actions.apply_due(trajectory, refused, program_resume);
    // Held with nothing left to let it go on: the machine stands there, and so ends the CSV. (A wait
    // for the spindle ends by itself.)
    if (actions.done() && trajectory.standing() && (!codes.runner().waiting() || codes.waits_for_operator())) {
      if (const auto& wait = codes.runner().waiting())
        std::cerr << fmt::format("nurbs-plan: note: the machine stands at {} from t = {:.3f} s and no --resume-at "
                                 "follows: the setpoints end there\n", wait->reason, wait->since_s);
      else
        std::cerr << fmt::format("nurbs-plan: note: the machine stands held at t = {:.3f} s and no action follows: "
                                 "the setpoints end there\n", trajectory.time());
      s.duration = trajectory.time();
      break;
    }
    if (!next_setpoint(motion, a.program, sp)) break;
    ++s.cycles;
    codes.cycle(trajectory.planner(), sp.t);
    // A new stop that still waits after this cycle is told once (one the spindle's model ends at once is not).
    if (codes.runner().waits() != told) {
      told = codes.runner().waits();
      if (const auto& wait = codes.runner().waiting()) {
        std::cerr << fmt::format("nurbs-plan: note: stop at t = {:.3f} s: {}{}\n", wait->since_s, wait->reason,
                                 codes.waits_for_operator() ? " (--resume-at T goes on)" : "");
        s.stops.push_back(*wait);
      }
    }
    if (rows) {
      try {
        const machine::MachineIo& io = codes.runner().io();
        rows->write(sp, {io.commanded_rpm(), codes.spindle_actual_rpm(), io.tool});
      } catch (const std::runtime_error& e) {
        throw interp::ProgramError(interp::SourceLocation{std::make_shared<const std::string>(a.program), sp.line, 1},
                                   e.what());
      }
    }
    if (const double f = trajectory.planner().override_factor(); f != override_factor) meter.set_override(override_factor = f);
    try {
      meter.add(sp);
    } catch (const std::runtime_error& e) {
      throw interp::ProgramError(interp::SourceLocation{std::make_shared<const std::string>(a.program), sp.line, 1},
                                 e.what());
    }
    s.peak_feed = std::max(s.peak_feed, sp.path.v);
    if ((s.cycles & 1023) == 0) progress.update(static_cast<std::uintmax_t>(std::max<std::streamoff>(in.tellg(), 0)), sp.t);
    if (sp.last) s.duration = sp.t;
  }
  progress.finish();
  for (const std::string& r : refused) std::cerr << "nurbs-plan: warning: " << r << '\n';
  if (!actions.done()) std::cerr << "nurbs-plan: warning: the program ended before some operator actions were due\n";
  s.blocks = motion.source().blocks();
  s.moves = motion.source().moves();
  s.lines_fitted = motion.fitter().stats().lines_fitted;
  s.fitted_curves = motion.fitter().stats().curves;
  s.length = trajectory.planner().stats().path_length_mm;
  s.chord_error = meter.max_chord_error();
  s.limits = meter.readings();
  // Without the joints' limits (to compare) the joints' readings are reported, not enforced: a robot's
  // Cartesian plan may break them, which is what the comparison shows.
  const bool joints = !(a.no_joint_limits && m.kinematics.kinematics->cartesian_dof() == 6);
  if (const auto worst = meter.worst_exceeded(joints); worst != meter.readings().end()) s.exceeded = worst->first;
  if (const auto& st = trajectory.planner().stats(); st.failed_replans > 0)
    std::cerr << fmt::format("nurbs-plan: warning: {} of {} lookahead re-plans failed and kept the previous plan{}{}\n",
                             st.failed_replans, st.failed_replans + st.replans, st.first_failure.empty() ? "" : "; first: ",
                             st.first_failure);
  return s;
}

int run(const Arguments& a) {
  machine::MachineFile machine = machine::load_machine_file(a.machine);
  apply_overrides(a, machine);
  // The path alone, as on a machine without spindle, coolant or program stops: nothing is checked or waited for.
  if (a.motion_only) machine.interpreter.machine_codes.reset();
  plan::OperatorSchedule actions = operator_schedule(a);
  std::ifstream in(a.program);
  if (!in) {
    std::cerr << a.program << ": error: cannot open the program\n";
    return 1;
  }
  // A program with an error never produces partial motion: validate all of it first.
  const interp::ProgramCheck check = interp::check_program_file(
      in, a.program,
      machine::ProgramTrajectory::interpreter_at(machine, machine::ProgramTrajectory::machine_start(machine).machine));
  if (!check.ok()) {
    std::cerr << check.error->what() << '\n';
    return 1;
  }
  if (a.check) {
    if (a.json) std::cout << fmt::format("{{\"program\": {}, \"ok\": true, \"blocks\": {}, \"lines\": {}}}\n", json_string(a.program), check.blocks, check.lines);
    else std::cout << fmt::format("{}: ok: {} blocks, {} lines\n", a.program, check.blocks, check.lines);
    return 0;
  }
  std::string csv_path = a.csv;
  if (csv_path.empty() && !a.plot.empty()) csv_path = (fs::temp_directory_path() / fmt::format("nurbs-plan-{}.csv", getpid())).string();
  // A file is written beside its place and renamed over it when complete; a device or pipe
  // (/dev/null, /dev/stdout) is written directly: renaming over it would replace the device.
  const bool to_file = !csv_path.empty() && (!fs::exists(csv_path) || fs::is_regular_file(csv_path));
  const std::string partial = to_file ? csv_path + ".part" : csv_path;
  std::optional<std::ofstream> csv;
  if (!csv_path.empty()) {
    csv.emplace(partial);
    if (!*csv) {
      std::cerr << csv_path << ": error: cannot write the CSV\n";
      return 1;
    }
  }
  Summary s;
  try {
    s = plan(a, machine, actions, csv ? &*csv : nullptr);
  } catch (...) {
    if (csv && to_file) csv->close(), fs::remove(partial);
    throw;
  }
  if (csv) {
    csv->close();
    if (to_file) fs::rename(partial, csv_path);
  }
  if (a.json) {
    std::string stops;
    for (const machine::ProgramWait& w : s.stops)
      stops += fmt::format("{}{{\"t\": {:.6f}, \"line\": {}, \"wait\": {}, \"reason\": {}}}", stops.empty() ? "" : ", ",
                           w.since_s, w.line, json_string(interp::to_string(w.kind)), json_string(w.reason));
    std::cout << fmt::format(
        "{{\"program\": {}, \"machine\": {}, \"blocks\": {}, \"moves\": {}, \"path_length_mm\": {:.6f}, "
        "\"duration_s\": {:.6f}, \"cycles\": {}, \"cycle_hz\": {}, \"peak_feed_mm_s\": {:.6f}, "
        "\"tolerance_mm\": {}, \"max_chord_error_mm\": {:.9f}, \"lines_fitted\": {}, \"fitted_curves\": {}, "
        "\"limits_ok\": {}, \"limits\": {}, \"stops\": [{}]}}\n",
        json_string(a.program), json_string(machine.name), s.blocks, s.moves, s.length, s.duration, s.cycles,
        machine.cycle_hz, s.peak_feed, machine.limits.tolerance_mm, s.chord_error, s.lines_fitted, s.fitted_curves,
        s.exceeded.empty() ? "true" : "false", limits_json(s.limits), stops);
  }
  else
    std::cout << fmt::format("{}: {} blocks, {} moves, {:.3f} mm in {:.3f} s ({} cycles at {} Hz), peak feed {:.3f} mm/s, "
                             "max chord error {:.6f} mm (tolerance {} mm)\n",
                             a.program, s.blocks, s.moves, s.length, s.duration, s.cycles, machine.cycle_hz,
                             s.peak_feed, s.chord_error, machine.limits.tolerance_mm);
  if (!s.exceeded.empty()) {
    // The plan's own setpoints break a limit: never a plan to run.
    const plan::LimitReading& r = s.limits.at(s.exceeded);
    std::cerr << fmt::format("{}:{}:1: error: the setpoints exceed the {} limit: {:.6g} {} where {:.6g} {} is allowed "
                             "(ratio {:.6f}) at t = {:.6f} s\n",
                             a.program, r.line, s.exceeded, r.value, r.unit, r.limit, r.unit, r.ratio, r.t);
    return 1;
  }
  if (!a.plot.empty()) {
    // Debian's python3: python3-matplotlib is installed for it (tools/install-deps.sh).
    const std::string cmd = fmt::format("/usr/bin/python3 '{}' '{}' '{}'", NURBSD_PLOT_SCRIPT, csv_path, a.plot);
    const int rc = std::system(cmd.c_str());
    if (a.csv.empty()) fs::remove(csv_path);
    if (rc != 0) {
      std::cerr << a.plot << ": error: the plot helper failed (" << NURBSD_PLOT_SCRIPT << ")\n";
      return 1;
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"nurbs-plan: plan a G-code or KRL (.src) program with a machine's limits, offline"};
  Arguments a;
  app.add_option("PROGRAM", a.program, "G-code program (.ngc), or KUKA KRL (.src) on a 6R machine")->required()->check(CLI::ExistingFile);
  app.add_option("--machine", a.machine, "machine file (machines/NAME.toml)")->required()->check(CLI::ExistingFile);
  app.add_option("--cycle-hz", a.cycle_hz, "interpolation rate, Hz (default: the machine's [cycle].hz)");
  app.add_option("--tolerance", a.tolerance, "chord tolerance, mm (default: [path].tolerance_mm)");
  app.add_option("--max-feed", a.max_feed, "path speed limit, mm/s (default: [path].max_feed_mm_s)");
  app.add_option("--max-accel", a.max_accel, "path acceleration limit, mm/s^2 (default: [path].max_accel_mm_s2)");
  app.add_option("--max-jerk", a.max_jerk, "path jerk limit, mm/s^3 (default: [path].max_jerk_mm_s3)");
  app.add_option("--fit-tolerance", a.fit_tolerance,
                 "fit runs of short lines with one curve within this (or a smaller G64 P), mm; 0: no fitting "
                 "(default: [path].fit_tolerance_mm)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--csv", a.csv, "write one row per cycle: t,x,y,z,feed,line,mx,my,mz,... ");
  app.add_flag("--json", a.json, "print a JSON summary on stdout");
  app.add_flag("--check", a.check, "only validate the program");
  app.add_flag("--no-joint-limits", a.no_joint_limits,
               "plan a robot's Cartesian path only, as if its joints had no speed or acceleration limits (to compare: the joints' "
               "measured ratios are reported, not enforced)");
  app.add_option("--plot", a.plot, "draw the path and the speed over time (PNG)");
  app.add_flag("--motion-only", a.motion_only,
               "plan the motion alone: spindle, coolant, tool and stop codes are neither checked against the machine "
               "nor waited for (M0/M1 only come to rest)");
  app.add_flag("--spindle-columns", a.spindle_columns,
               "end each CSV row with spindle_rpm (commanded, M4 negative), spindle_actual_rpm (modelled) and tool");
  app.add_option("--hold-at", a.hold_at, "feed hold at plan time T s (repeatable)");
  app.add_option("--resume-at", a.resume_at,
                 "resume after a hold, or at a program stop (M0, M1, M60, M6), at plan time T s (repeatable)");
  app.add_option("--override-at", a.override_at, "feed override F (0..2) from plan time T s, as T:F (repeatable)");
  app.add_option("--abort-at", a.abort_at, "stop along the path as fast as the limits allow at T s, and end");
  CLI11_PARSE(app, argc, argv);
  try {
    return run(a);
  } catch (const interp::ProgramError& e) {
    std::cerr << e.what() << '\n';
    return 1;
  } catch (const machine::MachineFileError& e) {
    std::cerr << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "nurbs-plan: error: " << e.what() << '\n';
    return 1;
  }
}
