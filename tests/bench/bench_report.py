"""Runs every bench_* executable of a Release build and the peer comparisons, prints one table and
writes it as JSON. Called by tools/bench; every ratio comes from figures measured in this run.

Usage: bench_report.py --build BUILD/release --out BUILD/bench --command "tools/bench ..." [--full]

tools/bench (well under 10 minutes on a 2-core machine) plans programs at sizes whose per-block figures
match the 1M-line ones within a few percent; --full (for a release) adds the 1M-line plans and the
10M-line interpreter run, and the size check that compares the two. Short figures are the median of
REPETITIONS runs with their range; the run's wall time and the CPU time of everything it ran are in the
table and in results.json.
"""
import argparse
import datetime
import json
import os
import platform
import re
import resource
import statistics
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
NS_PER = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}
# Repetitions of each Google Benchmark (median and range shown); benchmarks of one long iteration fewer.
REPETITIONS = 5
REPETITIONS_OF = {"bench_cycle": 3, "bench_realtime_loop": 3, "bench_trajectory": 1}
MIN_TIME_S = 0.1  # per repetition: 5 x 0.1 s measures a short benchmark as well as one 0.5 s run does

# bench_trajectory: each case in its own process, for its own peak memory. The default sizes' per-block
# figures match the 1M-line ones within a few percent (the size check of --full): the CAM program repeats
# its mix every few hundred lines, so 20k lines re-plan 3.55 times a block as 100k and 1M lines do
# (G06.2: 28.6 re-plans a curve at 2k and 10k curves; 2k's figure was 5 % off 10k's, so 10k).
TRAJECTORY_CASES = ["BM_PlanCamProgram/20000", "BM_PlanCamProgramFitted/20000", "BM_PlanNurbsProgram/10000",
                    "BM_TrajectoryNurbsProgram/1000"]
TRAJECTORY_FULL_CASES = ["BM_PlanCamProgram/100000", "BM_PlanCamProgram/1000000", "BM_PlanCamProgramFitted/100000",
                         "BM_PlanCamProgramFitted/1000000",
                         "BM_PlanCamProgramUnblended/1000000", "BM_PlanNurbsProgram/100000"]
# Memory flatness: the same streamed planning (exact-stop corners, so a block's re-plan stays local)
# at 10k and 100k lines; the peak must not grow with the program.
MEMORY_CASES = ["BM_PlanCamProgramUnblended/10000", "BM_PlanCamProgramUnblended/100000"]
# (default size, 1M-line) pairs whose per-block figures the size check compares (G06.2: 100k curves
# are 1.2M lines).
SIZE_CHECK = [("BM_PlanCamProgram/20000", "BM_PlanCamProgram/1000000"),
              ("BM_PlanCamProgramFitted/20000", "BM_PlanCamProgramFitted/1000000"),
              ("BM_PlanNurbsProgram/10000", "BM_PlanNurbsProgram/100000")]
SIZE_CHECK_TOLERANCE = 0.05
INTERPRETER_LINES, INTERPRETER_FULL_LINES = 1_000_000, 10_000_000
LIMITS_CASES = 24  # limits property cases per repetition (seeds 1-24: the CI run)
KR6_PROGRAMS = ["machines/samples/kr6-sample.src", "machines/samples/kr6-every-statement.src"]
SOURCE = HERE.parent.parent


class Steps:
    """Wall and CPU time of everything the report runs (CPU of waited-for children, so the sum is what
    the benchmarks cost on a quiet machine whatever the load)."""

    def __init__(self):
        self.rows = []

    def run(self, what, command, **kwargs):
        before, start = resource.getrusage(resource.RUSAGE_CHILDREN), time.monotonic()
        done = subprocess.run(command, check=True, **kwargs)
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
        self.rows.append({"what": what, "wall_s": time.monotonic() - start, "cpu_s": cpu})
        log(f"   {what}: {self.rows[-1]['wall_s']:.1f} s wall, {cpu:.1f} s CPU")
        return done

    def total(self, key):
        return sum(r[key] for r in self.rows)


STEPS = Steps()


def log(message):
    print(message, file=sys.stderr, flush=True)


def find_benchmarks(build):
    found = {}
    for path in sorted(build.rglob("bench_*")):
        if path.is_file() and os.access(path, os.X_OK) and "CMakeFiles" not in path.parts:
            found[path.name] = path
    return found


def median_of_repetitions(runs):
    """One run per benchmark: the median of its repetitions' times and counters, and in "range" each
    figure's (max - min) / median over the repetitions."""
    grouped = {}
    for r in runs:
        if r.get("run_type", "iteration") == "iteration" and not r.get("error_occurred"):
            grouped.setdefault(r.get("run_name", r["name"]), []).append(r)
    merged = {}
    for name, reps in grouped.items():
        m = dict(reps[0], name=name, repetitions=len(reps), range={})
        for key, value in reps[0].items():
            if isinstance(value, (int, float)) and not isinstance(value, bool) and key not in (
                    "family_index", "per_family_instance_index", "repetition_index", "threads", "repetitions"):
                values = [rep[key] for rep in reps]
                m[key] = statistics.median(values)
                m["range"][key] = (max(values) - min(values)) / abs(m[key]) if m[key] else 0.0
        merged[name] = m
    return merged


def run_google_benchmark(exe, out_dir, only=None, tag=None):
    tag = tag or exe.name
    out = out_dir / f"{tag.replace('/', '_')}.json"
    log(f"== {tag}")
    repetitions = REPETITIONS_OF.get(exe.name, REPETITIONS)
    flags = [f"--benchmark_out={out}", "--benchmark_out_format=json", f"--benchmark_repetitions={repetitions}"]
    if repetitions > 1:  # ours and the peer's repetitions interleaved, so the load drifts on both alike
        flags += [f"--benchmark_min_time={MIN_TIME_S}", "--benchmark_enable_random_interleaving=true"]
    if only:
        flags.append(f"--benchmark_filter=^{only}$")
    with open(out_dir / f"{tag.replace('/', '_')}.log", "w") as console:
        STEPS.run(tag, [str(exe), *flags], stdout=console, stderr=subprocess.STDOUT)
    return median_of_repetitions(json.loads(out.read_text())["benchmarks"])


STANDARD_KEYS = {"name", "family_index", "per_family_instance_index", "run_name", "run_type", "repetitions",
                 "repetition_index", "threads", "iterations", "real_time", "cpu_time", "time_unit", "label",
                 "error_occurred", "error_message", "aggregate_name", "aggregate_unit", "range"}


def time_key(run):
    return "real_time" if run["name"].endswith(("/real_time", "/manual_time")) else "cpu_time"


def ns(run):
    """CPU time per iteration: on a shared machine wall time also counts the other jobs' share."""
    return run[time_key(run)] * NS_PER[run["time_unit"]]


def spread(run, key=None):
    """The range of a figure over its repetitions, relative to the median; None for one repetition."""
    if run is None or run.get("repetitions", 1) < 2:
        return None
    return run["range"].get(key or time_key(run))


def counters(run):
    return {k: v for k, v in run.items() if k not in STANDARD_KEYS}


def peak_memory(what, command):
    """Runs command under /usr/bin/time -v: its stdout and the maximum resident set size in MiB."""
    done = STEPS.run(what, ["/usr/bin/time", "-v", *command], capture_output=True, text=True)
    rss_kib = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", done.stderr).group(1))
    return done.stdout, rss_kib / 1024.0


def write_g062_program(path, lines):
    """A program of nothing but Fanuc G06.2 curves: order 4, 48 control points each, rational."""
    with open(path, "w") as f:
        f.write("G21 G17 G90 G94\nG0 X0 Y0 Z5\nG1 Z-1 F1200\n")
        written, x, y, direction = 3, 0.0, 0.0, 1.0
        points = 48
        while written + points + 4 <= lines:
            f.write(f"G6.2 X{x:.4f} Y{y:.4f} R1 K0 P4\n")
            for i in range(1, points):
                x += 0.3 * direction
                y += 0.2 if i % 2 else -0.1
                knot = 0 if i < 4 else i - 3
                f.write(f"X{x:.4f} Y{y:.4f} R{1.0 + 0.1 * (i % 3):.1f} K{knot}\n")
            f.write(f"K{points - 3}\n" * 4)
            written += points + 4
            direction = -direction


class Table:
    def __init__(self):
        self.rows = []

    def add(self, section, what, ours, peer=None, unit="", peer_name=None, note="", ours_range=None,
            peer_range=None):
        """ours_range, peer_range: (max - min) / median over the repetitions."""
        ratio = ours / peer if (ours is not None and peer not in (None, 0)) else None
        self.rows.append({"section": section, "what": what, "unit": unit, "ours": ours, "peer": peer,
                          "peer_name": peer_name, "ratio": ratio, "note": note, "ours_range": ours_range,
                          "peer_range": peer_range})

    def text(self):
        def fmt(v):
            if v is None:
                return "-"
            if isinstance(v, str):
                return v
            if v != 1 and abs(v - 1) < 1e-3:  # duration ratios: show how far from 1
                return f"1 {'+' if v > 1 else '-'} {abs(v - 1):.2g}"
            if v != 0 and (abs(v) < 1e-3 or abs(v) >= 1e7):
                return f"{v:.3g}"
            return f"{v:.4g}" if abs(v) < 100 else f"{v:,.0f}"
        def pct(v):
            return "-" if v is None else f"{100 * v:.2g} %"
        header = ["measured", "unit", "ours", "range", "peer", "peer figure", "range", "ratio ours/peer"]
        body = [[r["what"], r["unit"], fmt(r["ours"]), pct(r["ours_range"]), r["peer_name"] or "-", fmt(r["peer"]),
                 pct(r["peer_range"]), fmt(r["ratio"])] for r in self.rows]
        lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
        section = None
        for r, cells in zip(self.rows, body):
            if r["section"] != section:
                section = r["section"]
                lines.append(f"| **{section}** |" + " |" * (len(header) - 1))
            note = f" ({r['note']})" if r["note"] else ""
            cells[0] += note
            lines.append("| " + " | ".join(cells) + " |")
        return "\n".join(lines)


def nurbs_and_arc_length(t, runs):
    curves = {0: "circle r200", 1: "cubic", 2: "rational cubic", 3: "parabola"}
    for i, name in curves.items():
        ours, occt = runs[f"BM_NurbsD2Ours/curve:{i}"], runs[f"BM_NurbsD2Occt/curve:{i}"]
        t.add("NURBS point + 2 derivatives", f"D2 time, {name}", ns(ours), ns(occt), "ns/eval",
              "OpenCASCADE Geom_BSplineCurve::D2", ours_range=spread(ours), peer_range=spread(occt))
        t.add("NURBS point + 2 derivatives", f"max relative difference to OCCT, {name}",
              ours["max_rel_diff"], unit="-", note="4096 parameters")
    for i, name in curves.items():
        ours, occt = runs[f"BM_ArcLengthOurs/curve:{i}"], runs[f"BM_ArcLengthOcct/curve:{i}"]
        t.add("Arc length, tolerance 1e-9", f"time, {name}", ns(ours) / 1e3, ns(occt) / 1e3, "us",
              "OCCT GCPnts_AbscissaPoint::Length", note="ours builds the whole s(u) table",
              ours_range=spread(ours), peer_range=spread(occt))
        if "abs_error_mm" in ours:
            t.add("Arc length, tolerance 1e-9", f"error to the exact length, {name}", ours["abs_error_mm"],
                  occt["abs_error_mm"], "mm", "OCCT GCPnts_AbscissaPoint::Length")
        else:
            t.add("Arc length, tolerance 1e-9", f"difference ours - OCCT, {name}", ours["diff_to_occt_mm"],
                  unit="mm", note="no closed form")


def inverse_kinematics(t, runs):
    s = "6R inverse kinematics, KR6 R900, 1024 poses"
    opw, acc = runs["BM_OpwInverse"], runs["BM_IkAccuracyOpwVsKdl/iterations:1"]
    for eps in (5, 12):
        kdl = runs[f"BM_KdlLmaInverse/eps_exp:{eps}"]
        t.add(s, f"time per solve (KDL eps 1e-{eps})", ns(opw), ns(kdl), "ns",
              "Orocos KDL ChainIkSolverPos_LMA", ours_range=spread(opw), peer_range=spread(kdl))
    t.add(s, "worst position error", acc["opw_max_pos_err_mm"], acc["kdl_max_pos_err_mm"], "mm",
          "KDL LMA eps 1e-12")
    t.add(s, "worst orientation error", acc["opw_max_rot_err_rad"], acc["kdl_max_rot_err_rad"], "rad",
          "KDL LMA eps 1e-12")
    t.add(s, "failed solves", acc["opw_failed"], acc["kdl_failed"], "of 1024", "KDL LMA eps 1e-12")


def scurve_vs_ruckig(t, runs, exe, out_dir):
    problems = out_dir / "scurve_problems.txt"
    STEPS.run("S-curve problems for Ruckig", [str(exe), f"--write-problems={problems}"], stdout=subprocess.DEVNULL)
    done = STEPS.run("Ruckig", [sys.executable, str(HERE / "scurve_vs_ruckig.py"), str(problems)],
                     capture_output=True, text=True)
    peer = json.loads(done.stdout)
    s = "Jerk-limited 1-axis profile (zero acceleration at the ends)"
    for key, arg, name in (("rest_to_rest", 0, "rest to rest"), ("with_speeds", 1, "start and end speeds")):
        p, ours = peer[key], runs[f"BM_SCurveRandom/with_speeds:{arg}"]
        note = f"{p['problems']} random problems"
        t.add(s, f"duration ours/Ruckig, mean, {name}", p["ratio_mean"], 1.0, "-", "Ruckig (time-optimal)", note)
        t.add(s, f"duration ours/Ruckig, max, {name}", p["ratio_max"], 1.0, "-", "Ruckig (time-optimal)", note)
        t.add(s, f"time per calculation, {name}", ns(ours), p["ruckig_ns_per_calc"], "ns",
              "Ruckig via its Python binding", "peer time includes the Python call; peer: one run",
              ours_range=spread(ours))
    return peer


def whole_cycle(t, runs):
    s = "Whole cycle: interpolation + IK + RPDO/SYNC frames, 1M cycles"
    for name, key in (("gantry-xyz", "BM_CycleGantry"), ("kr6r900", "BM_CycleKr6")):
        r = runs[f"{key}/iterations:1"]
        for q in ("p50", "p99", "p999", "max"):
            t.add(s, f"{name} cycle cost {q}", r[f"{q}_us"], unit="us", ours_range=spread(r, f"{q}_us"))
        t.add(s, f"{name} highest rate with 90 % idle (p99)", r["rate_90idle_p99_hz"] / 1e3, unit="kHz",
              ours_range=spread(r, "rate_90idle_p99_hz"))
        t.add(s, f"{name} highest rate with 90 % idle (max)", r["rate_90idle_max_hz"] / 1e3, unit="kHz",
              ours_range=spread(r, "rate_90idle_max_hz"))
        if r["ik_failures"]:
            t.add(s, f"{name} IK failures", r["ik_failures"], unit="cycles")


def interpreter_throughput(t, exes, out_dir, lines):
    s = "Interpreter throughput"
    interp = exes["bench_interp"]
    stdout, rss = peak_memory("interpreter, streamed", [str(interp), f"--stream-lines={lines}"])
    blocks = float(re.search(r"blocks_per_s (\d+)", stdout).group(1))
    t.add(s, f"CAM mix (G1/G3/G6.2), {lines // 1000}k lines streamed", blocks, unit="blocks/s")
    t.add(s, "CAM mix, streamed, peak memory", rss, unit="MiB")
    program = out_dir / "g062_1M.ngc"
    write_g062_program(program, 1_000_000)
    stdout, rss = peak_memory("interpreter, G06.2 file", [str(interp), f"--file={program}"])
    blocks = float(re.search(r"blocks_per_s (\d+)", stdout).group(1))
    seconds = float(re.search(r"seconds ([\d.]+)", stdout).group(1))
    t.add(s, "G06.2 file, 1M lines (order 4, 48 points a curve)", blocks, unit="curves/s")
    t.add(s, "G06.2 file", 1_000_000 / seconds, unit="lines/s")
    t.add(s, "G06.2 file, peak memory", rss, unit="MiB")
    program.unlink()


def run_trajectory_cases(exe, out_dir, cases):
    runs = {}
    for case in cases:
        runs.update(run_google_benchmark(exe, out_dir, only=case + "(/iterations:1)?", tag=f"bench_trajectory {case}"))
    return {name.removesuffix("/iterations:1"): r for name, r in runs.items()}


def planning_throughput(t, runs):
    s = "Trajectory planner (interpreter -> lookahead -> published pieces), one run each"
    for name, r in runs.items():
        if "blocks_per_s" in r:
            blocks = r["blocks_per_s"] * r["cpu_time"] * NS_PER[r["time_unit"]] / 1e9
            t.add(s, name, r["blocks_per_s"], unit="blocks/s",
                  note=f"peak RSS {r['peak_rss_MB']:.1f} MB; {r['replans'] / blocks:.3f} re-plans a block, "
                       f"{r['failed_replans']:.0f} failed")
        elif "cycles_per_s" in r:
            t.add(s, name, r["cycles_per_s"], unit="cycles/s", note=f"planning + 1 ms interpolation; "
                                                                    f"peak RSS {r['peak_rss_MB']:.1f} MB")


def size_check(t, runs):
    """The default sizes stand for the 1M-line programs: their per-block figures agree (--full only)."""
    s = f"Size check (tools/bench --full): per-block figure of the default size / the 1M-line one"
    ok = True
    for small, big in SIZE_CHECK:
        if small not in runs or big not in runs:
            continue
        ratio = runs[small]["blocks_per_s"] / runs[big]["blocks_per_s"]
        within = abs(ratio - 1) <= SIZE_CHECK_TOLERANCE
        ok = ok and within
        t.add(s, f"{small} / {big}", runs[small]["blocks_per_s"], runs[big]["blocks_per_s"], "blocks/s", big,
              note="within 5 %" if within else "NOT within 5 %: pick a larger default size")
        log(f"size check: {small} {runs[small]['blocks_per_s']:.0f} / {big} {runs[big]['blocks_per_s']:.0f} blocks/s "
            f"= {ratio:.3f} ({'ok' if within else 'NOT within 5 %'})")
    return ok


def memory_flatness(t, runs):
    s = "Memory flatness: the same streamed planning at 10x the length (own process each)"
    small, big = (runs.get(c) for c in MEMORY_CASES) if len(MEMORY_CASES) == 2 else (None, None)
    if small is None or big is None:
        t.add(s, "peak RSS", None, note="not measured")
        return
    t.add(s, f"peak RSS, {MEMORY_CASES[1]} vs {MEMORY_CASES[0]}", big["peak_rss_MB"], small["peak_rss_MB"], "MB",
          MEMORY_CASES[0], note=f"{big['blocks_per_s']:.0f} vs {small['blocks_per_s']:.0f} blocks/s")


def security_cost(t, runs):
    """DDS Security against none, same wrapper, same process: what authentication and encryption cost."""
    s = "DDS Security cost (client and daemon side in two processes, loopback; ratio = secured / insecure)"
    for family, what in (("bench_dds_command_round_trip/{}/real_time", "command round trip"),
                         ("bench_dds_status_latency/{}/manual_time", "status publish to client read")):
        insecure = runs.get(family.format(0))
        secured = runs.get(family.format(1))
        if insecure is None or secured is None:
            t.add(s, what, None, note="not measured")
            continue
        t.add(s, what, ns(secured) / 1e3, peer=ns(insecure) / 1e3, unit="us", peer_name="insecure",
              note="EC P-256 identities, everything ENCRYPTed (AES-GCM); wall time",
              ours_range=spread(secured), peer_range=spread(insecure))


def limits_property(t, build):
    """Cases of the limits property (tools/plan-limits-soak) per second: what a soak of N cases costs."""
    s = "Limits property (PlanLimitsPropertyTest, tools/plan-limits-soak)"
    exe = build / "tests/tools/plan_limits_property_tests"
    rates, cpu_rates, setpoints = [], [], 0.0
    for rep in range(3):
        env = dict(os.environ, NURBSD_LIMITS_CASES=str(LIMITS_CASES), NURBSD_LIMITS_SEED="1")
        done = STEPS.run(f"limits property, {LIMITS_CASES} cases", [str(exe), "--gtest_brief=1"], env=env,
                         capture_output=True, text=True)
        step = STEPS.rows[-1]
        rates.append(LIMITS_CASES / step["wall_s"])
        cpu_rates.append(LIMITS_CASES / step["cpu_s"])
        setpoints = float(re.search(r"; (\d+) setpoints", done.stdout).group(1))
    def rng(v):
        return (max(v) - min(v)) / statistics.median(v)
    t.add(s, "cases per CPU second", statistics.median(cpu_rates), unit="cases/s", ours_range=rng(cpu_rates),
          note=f"seeds 1-{LIMITS_CASES}, 3 runs; {setpoints:.0f} setpoints measured")
    t.add(s, "cases per wall second (this machine's load)", statistics.median(rates), unit="cases/s",
          ours_range=rng(rates))


def planning_lead(t, build):
    """How far ahead of the machine the daemon's planner can run on the KR6: planned seconds per second
    of planning, from nurbs-plan (the daemon's JobPlanner runs the same ProgramTrajectory)."""
    s = "Planning lead on the KR6 R900 (nurbs-plan: plan + interpolate + joint limits, 1 kHz)"
    exe = build / "tools/nurbs-plan/nurbs-plan"
    for program in KR6_PROGRAMS:
        leads, planned = [], 0.0
        for rep in range(3):
            done = STEPS.run(f"nurbs-plan {Path(program).name}", [str(exe), str(SOURCE / program), "--machine",
                             str(SOURCE / "machines/kr6r900.toml"), "--json"], capture_output=True, text=True)
            planned = json.loads(done.stdout)["duration_s"]
            leads.append(planned / STEPS.rows[-1]["cpu_s"])
        t.add(s, f"{Path(program).name}: planned s per CPU s", statistics.median(leads), unit="s/s",
              ours_range=(max(leads) - min(leads)) / statistics.median(leads),
              note=f"{planned:.1f} s of motion, 3 runs; whole process, start-up included")


def web_latency(t, build):
    s = "Web pendant status latency (DDS sample -> nurbsd-web -> server-sent event read by a client)"
    done = STEPS.run("web pendant latency", [sys.executable, str(HERE / "web_status_latency.py"),
                     "--web", str(build / "tools/nurbsd-web/nurbsd-web"),
                     "--source", str(build / "tests/bench/web_status_source"),
                     "--machine-file", str(SOURCE / "machines/gantry-xyz.toml")], capture_output=True, text=True)
    r = json.loads(done.stdout)
    note = f"{r['samples']} statuses at 50 Hz, {r['lost']} lost; insecure loopback, wall time"
    t.add(s, "latency median", r["median_us"] / 1e3, unit="ms", note=note)
    t.add(s, "latency p90", r["p90_us"] / 1e3, unit="ms")
    t.add(s, "latency max", r["max_us"] / 1e3, unit="ms")


def toppra_vs_nurbsd(t):
    """TOPP-RA against nurbsd on the robot family (time ratio, planning cost per metre): built on
    branch `topp`, which replaces this placeholder."""
    s = "TOPP-RA vs nurbsd, robot family"
    t.add(s, "path time ours/TOPP-RA", None, peer_name="toppra (PyPI)", note="branch topp")
    t.add(s, "planning cost per metre", None, peer_name="toppra (PyPI)", note="branch topp")


def other_benchmarks(t, name, runs):
    for run_name, r in runs.items():
        shown = ", ".join(f"{k}={v:.4g}" for k, v in counters(r).items() if isinstance(v, (int, float)))
        t.add(f"{name} (no peer)", run_name, r[time_key(r)], unit=r["time_unit"], note=shown, ours_range=spread(r))


def this_run(t, wall):
    s = "This run (wall time on this machine's load; CPU time is what a quiet machine needs)"
    t.add(s, "wall time of the runs", wall, unit="s")
    t.add(s, "CPU time of everything run, summed", STEPS.total("cpu_s"), unit="s")
    for r in sorted(STEPS.rows, key=lambda r: -r["cpu_s"])[:8]:
        t.add(s, f"of which {r['what']}", r["cpu_s"], unit="s CPU", note=f"{r['wall_s']:.0f} s wall")


def peer_versions():
    versions = {}
    for package in ("libocct-foundation-dev", "liborocos-kdl-dev", "libbenchmark-dev"):
        done = subprocess.run(["dpkg-query", "-W", "-f=${Version}", package], capture_output=True, text=True)
        versions[package] = done.stdout or "not installed"
    import ruckig
    versions["ruckig (PyPI)"] = getattr(ruckig, "__version__", "unknown")
    return versions


def cpu_model():
    for line in Path("/proc/cpuinfo").read_text().splitlines():
        if line.startswith("model name"):
            return line.split(":", 1)[1].strip()
    return platform.processor()


def commit():
    done = subprocess.run(["git", "-C", str(SOURCE), "describe", "--always", "--dirty"], capture_output=True, text=True)
    return done.stdout.strip() or "unknown"


def readme_section(report, text):
    return (f"Measured {report['date']} on `nproc` {report['nproc']}, \"{report['cpu']}\", load average "
            f"{report['load_average_at_end'][0]:.1f} at the end, commit `{report['commit']}`, command "
            f"`{report['command']}`: {report['run_seconds']:.0f} s of runs on a built tree, "
            f"{report['cpu_seconds']:.0f} s of CPU summed.\n\n{text}\n")


def write_readme(readme, section):
    """Replaces the text between the performance section's markers with this run's table."""
    begin, end = "<!-- tools/bench results: begin -->", "<!-- tools/bench results: end -->"
    text = readme.read_text()
    if begin not in text or end not in text:
        sys.exit(f"{readme}: no {begin} ... {end} markers")
    before, rest = text.split(begin, 1)
    after = rest.split(end, 1)[1]
    readme.write_text(f"{before}{begin}\n{section}{end}{after}")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--build", type=Path, required=True)
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument("--command", required=True)
    parser.add_argument("--setup-seconds", type=float, default=0.0, help="install and build time before this")
    parser.add_argument("--full", action="store_true", help="also the 1M-line plans and the 10M-line interpreter run")
    parser.add_argument("--readme", type=Path, help="write the table into this README's performance section")
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    started = time.monotonic()

    exes = find_benchmarks(args.build)
    separate = {"bench_trajectory"}  # one process per case (below)
    results = {name: run_google_benchmark(exe, args.out) for name, exe in exes.items() if name not in separate}
    trajectory = run_trajectory_cases(exes["bench_trajectory"], args.out,
                                      TRAJECTORY_CASES + MEMORY_CASES + (TRAJECTORY_FULL_CASES if args.full else []))
    table = Table()
    compared = {"bench_opencascade", "bench_kinematics", "bench_scurve", "bench_cycle", "bench_dds_round_trip"}
    nurbs_and_arc_length(table, results["bench_opencascade"])
    inverse_kinematics(table, results["bench_kinematics"])
    log("== Ruckig")
    scurve_vs_ruckig(table, results["bench_scurve"], exes["bench_scurve"], args.out)
    whole_cycle(table, results["bench_cycle"])
    log("== interpreter")
    interpreter_throughput(table, exes, args.out, INTERPRETER_FULL_LINES if args.full else INTERPRETER_LINES)
    planning_throughput(table, {k: v for k, v in trajectory.items() if k not in MEMORY_CASES})
    sizes_ok = size_check(table, trajectory)
    memory_flatness(table, trajectory)
    security_cost(table, results.get("bench_dds_round_trip", {}))
    log("== web pendant")
    web_latency(table, args.build)
    log("== limits property")
    limits_property(table, args.build)
    log("== planning lead")
    planning_lead(table, args.build)
    toppra_vs_nurbsd(table)
    for name, runs in results.items():
        if name not in compared:
            other_benchmarks(table, name, runs)
    run_seconds = time.monotonic() - started
    this_run(table, run_seconds)

    text = table.text()
    print(text)
    report = {
        "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "nproc": len(os.sched_getaffinity(0)),
        "cpu": cpu_model(),
        "load_average_at_end": os.getloadavg(),
        "commit": commit(),
        "peers": peer_versions(),
        "command": args.command,
        "setup_seconds": args.setup_seconds,
        "run_seconds": round(run_seconds, 1),
        "cpu_seconds": round(STEPS.total("cpu_s"), 1),
        "steps": STEPS.rows,
        "benchmarks": sorted(exes),
        "repetitions": {"default": REPETITIONS, **REPETITIONS_OF},
        "trajectory_cases": sorted(trajectory),
        "size_check_ok": sizes_ok,
        "rows": table.rows,
    }
    (args.out / "results.json").write_text(json.dumps(report, indent=1))
    (args.out / "results.md").write_text(readme_section(report, text))
    if args.readme:
        write_readme(args.readme, readme_section(report, text))
    log(f"wrote {args.out / 'results.json'}: {report['run_seconds']:.0f} s of runs, "
        f"{report['cpu_seconds']:.0f} s of CPU summed")
    if not sizes_ok:
        sys.exit("size check failed: a default size's per-block figure is not within 5 % of the 1M-line one")


if __name__ == "__main__":
    main()
