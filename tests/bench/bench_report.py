"""Runs every bench_* executable of a Release build and the peer comparisons, prints one table and
writes it as JSON. Called by tools/bench; every ratio comes from figures measured in this run.

Usage: bench_report.py --build BUILD/release --out BUILD/bench --command "tools/bench ..."
"""
import argparse
import datetime
import json
import os
import platform
import re
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
PROGRAM_LINES = 1_000_000
# Only the 1M-line programs of bench_trajectory (its 100k-line runs are scaling points): the whole
# script must stay under 15 minutes on a shared 2-core machine.
FILTERS = {"bench_trajectory": "BM_PlanCamProgram/1000000|BM_PlanNurbsProgram/100000|BM_TrajectoryNurbsProgram"}
NS_PER = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}


def log(message):
    print(message, file=sys.stderr, flush=True)


def find_benchmarks(build):
    found = {}
    for path in sorted(build.rglob("bench_*")):
        if path.is_file() and os.access(path, os.X_OK) and "CMakeFiles" not in path.parts:
            found[path.name] = path
    return found


def run_google_benchmark(exe, out_dir):
    out = out_dir / f"{exe.name}.json"
    log(f"== {exe.name}")
    start = time.monotonic()
    with open(out_dir / f"{exe.name}.log", "w") as console:
        only = [f"--benchmark_filter={FILTERS[exe.name]}"] if exe.name in FILTERS else []
        subprocess.run([str(exe), f"--benchmark_out={out}", "--benchmark_out_format=json", *only], check=True,
                       stdout=console, stderr=subprocess.STDOUT)
    log(f"   {time.monotonic() - start:.0f} s")
    runs = json.loads(out.read_text())["benchmarks"]
    return {r["name"]: r for r in runs if r.get("run_type", "iteration") == "iteration"}


STANDARD_KEYS = {"name", "family_index", "per_family_instance_index", "run_name", "run_type", "repetitions",
                 "repetition_index", "threads", "iterations", "real_time", "cpu_time", "time_unit", "label",
                 "error_occurred", "error_message", "aggregate_name", "aggregate_unit"}


def ns(run):
    """CPU time per iteration: on a shared machine wall time also counts the other jobs' share."""
    key = "real_time" if run["name"].endswith("/real_time") else "cpu_time"
    return run[key] * NS_PER[run["time_unit"]]


def counters(run):
    return {k: v for k, v in run.items() if k not in STANDARD_KEYS}


def peak_memory(command):
    """Runs command under /usr/bin/time -v: its stdout and the maximum resident set size in MiB."""
    done = subprocess.run(["/usr/bin/time", "-v", *command], check=True, capture_output=True, text=True)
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

    def add(self, section, what, ours, peer=None, unit="", peer_name=None, note="", lower_is_better=True):
        ratio = ours / peer if (ours is not None and peer not in (None, 0)) else None
        self.rows.append({"section": section, "what": what, "unit": unit, "ours": ours, "peer": peer,
                          "peer_name": peer_name, "ratio": ratio, "note": note})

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
        header = ["measured", "unit", "ours", "peer", "peer figure", "ratio ours/peer"]
        body = [[r["what"], r["unit"], fmt(r["ours"]), r["peer_name"] or "-", fmt(r["peer"]),
                 fmt(r["ratio"])] for r in self.rows]
        lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
        section = None
        for r, cells in zip(self.rows, body):
            if r["section"] != section:
                section = r["section"]
                lines.append(f"| **{section}** | | | | | |")
            note = f" ({r['note']})" if r["note"] else ""
            cells[0] += note
            lines.append("| " + " | ".join(cells) + " |")
        return "\n".join(lines)


def nurbs_and_arc_length(t, runs):
    curves = {0: "circle r200", 1: "cubic", 2: "rational cubic", 3: "parabola"}
    for i, name in curves.items():
        ours, occt = runs[f"BM_NurbsD2Ours/curve:{i}"], runs[f"BM_NurbsD2Occt/curve:{i}"]
        t.add("NURBS point + 2 derivatives", f"D2 time, {name}", ns(ours), ns(occt), "ns/eval",
              "OpenCASCADE Geom_BSplineCurve::D2")
        t.add("NURBS point + 2 derivatives", f"max relative difference to OCCT, {name}",
              ours["max_rel_diff"], unit="-", note="4096 parameters")
    for i, name in curves.items():
        ours, occt = runs[f"BM_ArcLengthOurs/curve:{i}"], runs[f"BM_ArcLengthOcct/curve:{i}"]
        t.add("Arc length, tolerance 1e-9", f"time, {name}", ns(ours) / 1e3, ns(occt) / 1e3, "us",
              "OCCT GCPnts_AbscissaPoint::Length", note="ours builds the whole s(u) table")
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
              "Orocos KDL ChainIkSolverPos_LMA")
    t.add(s, "worst position error", acc["opw_max_pos_err_mm"], acc["kdl_max_pos_err_mm"], "mm",
          "KDL LMA eps 1e-12")
    t.add(s, "worst orientation error", acc["opw_max_rot_err_rad"], acc["kdl_max_rot_err_rad"], "rad",
          "KDL LMA eps 1e-12")
    t.add(s, "failed solves", acc["opw_failed"], acc["kdl_failed"], "of 1024", "KDL LMA eps 1e-12")


def scurve_vs_ruckig(t, runs, exe, out_dir):
    problems = out_dir / "scurve_problems.txt"
    subprocess.run([str(exe), f"--write-problems={problems}"], check=True)
    venv_python = Path(sys.executable)
    done = subprocess.run([str(venv_python), str(HERE / "scurve_vs_ruckig.py"), str(problems)], check=True,
                          capture_output=True, text=True)
    peer = json.loads(done.stdout)
    s = "Jerk-limited 1-axis profile (zero acceleration at the ends)"
    for key, arg, name in (("rest_to_rest", 0, "rest to rest"), ("with_speeds", 1, "start and end speeds")):
        p, ours = peer[key], runs[f"BM_SCurveRandom/with_speeds:{arg}"]
        note = f"{p['problems']} random problems"
        t.add(s, f"duration ours/Ruckig, mean, {name}", p["ratio_mean"], 1.0, "-", "Ruckig (time-optimal)", note)
        t.add(s, f"duration ours/Ruckig, max, {name}", p["ratio_max"], 1.0, "-", "Ruckig (time-optimal)", note)
        t.add(s, f"time per calculation, {name}", ns(ours), p["ruckig_ns_per_calc"], "ns",
              "Ruckig via its Python binding", "peer time includes the Python call")
    return peer


def whole_cycle(t, runs):
    s = "Whole cycle: interpolation + IK + RPDO/SYNC frames, 1M cycles"
    for name, key in (("gantry-xyz", "BM_CycleGantry"), ("kr6r900", "BM_CycleKr6")):
        r = runs[f"{key}/iterations:1"]
        for q in ("p50", "p99", "p999", "max"):
            t.add(s, f"{name} cycle cost {q}", r[f"{q}_us"], unit="us")
        t.add(s, f"{name} highest rate with 90 % idle (p99)", r["rate_90idle_p99_hz"] / 1e3, unit="kHz")
        t.add(s, f"{name} highest rate with 90 % idle (max)", r["rate_90idle_max_hz"] / 1e3, unit="kHz")
        if r["ik_failures"]:
            t.add(s, f"{name} IK failures", r["ik_failures"], unit="cycles")


def planning_throughput(t, exes, out_dir, trajectory_runs):
    s = f"Planning throughput, {PROGRAM_LINES // 1000}k-line programs"
    interp = exes["bench_interp"]
    stdout, rss = peak_memory([str(interp), f"--stream-lines={PROGRAM_LINES}"])
    blocks = float(re.search(r"blocks_per_s (\d+)", stdout).group(1))
    t.add(s, "interpreter, CAM mix (G1/G3/G6.2), streamed", blocks, unit="blocks/s")
    t.add(s, "interpreter, CAM mix, peak memory", rss, unit="MiB")
    program = out_dir / "g062_1M.ngc"
    write_g062_program(program, PROGRAM_LINES)
    stdout, rss = peak_memory([str(interp), f"--file={program}"])
    blocks = float(re.search(r"blocks_per_s (\d+)", stdout).group(1))
    seconds = float(re.search(r"seconds ([\d.]+)", stdout).group(1))
    t.add(s, "interpreter, G06.2 file (order 4, 48 points a curve)", blocks, unit="curves/s")
    t.add(s, "interpreter, G06.2 file", PROGRAM_LINES / seconds, unit="lines/s")
    t.add(s, "interpreter, G06.2 file, peak memory", rss, unit="MiB")
    if not trajectory_runs:
        t.add(s, "trajectory planner", None, note="bench_trajectory not on this branch")
    for name, r in trajectory_runs.items():
        if "blocks_per_s" in r:
            t.add(s, f"trajectory planner, {name}", r["blocks_per_s"], unit="blocks/s",
                  note=f"peak RSS {r['peak_rss_MB']:.1f} MB, whole process")


def security_cost(t, runs):
    """DDS Security against none, same wrapper, same process: what authentication and encryption cost."""
    s = "DDS Security cost (two participants in one process; ratio = secured / insecure)"
    for family, what in (("bench_dds_command_round_trip", "command round trip"),
                         ("bench_dds_status_latency", "status publish to client read")):
        insecure = runs.get(f"{family}/0/real_time")
        secured = runs.get(f"{family}/1/real_time")
        if insecure is None or secured is None:
            t.add(s, what, None, note="not measured")
            continue
        t.add(s, what, ns(secured) / 1e3, peer=ns(insecure) / 1e3, unit="us", peer_name="insecure",
              note="EC P-256 identities, everything ENCRYPTed (AES-GCM)")


def other_benchmarks(t, name, runs):
    for run_name, r in runs.items():
        shown = ", ".join(f"{k}={v:.4g}" for k, v in counters(r).items())
        key = "real_time" if run_name.endswith("/real_time") else "cpu_time"
        t.add(f"{name} (no peer)", run_name, r[key], unit=r["time_unit"], note=shown)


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


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--build", type=Path, required=True)
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument("--command", required=True)
    parser.add_argument("--setup-seconds", type=float, default=0.0, help="install and build time before this")
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    started = time.monotonic()

    exes = find_benchmarks(args.build)
    results = {name: run_google_benchmark(exe, args.out) for name, exe in exes.items()}
    table = Table()
    compared = {"bench_opencascade", "bench_kinematics", "bench_scurve", "bench_cycle", "bench_dds_round_trip"}
    nurbs_and_arc_length(table, results["bench_opencascade"])
    inverse_kinematics(table, results["bench_kinematics"])
    log("== Ruckig")
    scurve_vs_ruckig(table, results["bench_scurve"], exes["bench_scurve"], args.out)
    whole_cycle(table, results["bench_cycle"])
    log("== planning throughput")
    planning_throughput(table, exes, args.out, results.get("bench_trajectory", {}))
    security_cost(table, results.get("bench_dds_round_trip", {}))
    for name, runs in results.items():
        if name not in compared:
            other_benchmarks(table, name, runs)

    text = table.text()
    print(text)
    report = {
        "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "nproc": len(os.sched_getaffinity(0)),
        "cpu": cpu_model(),
        "load_average_at_end": os.getloadavg(),
        "peers": peer_versions(),
        "command": args.command,
        "setup_seconds": args.setup_seconds,
        "run_seconds": round(time.monotonic() - started, 1),
        "benchmarks": sorted(exes),
        "benchmark_filters": FILTERS,
        "rows": table.rows,
    }
    (args.out / "results.json").write_text(json.dumps(report, indent=1))
    (args.out / "results.md").write_text(text + "\n")
    log(f"wrote {args.out / 'results.json'} ({report['run_seconds']} s of runs)")


if __name__ == "__main__":
    main()
