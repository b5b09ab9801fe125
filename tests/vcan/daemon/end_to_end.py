#!/usr/bin/env python3
"""In the VM, on vcan0: nurbsd (its CANopen master) and nurbs-drive-sim --record as separate
processes, commanded by the independent Cyclone DDS Python client of tests/integration.

  1. mix.ngc (a line, an arc, a G06.2 NURBS): every target position the simulated drives received
     during the job, converted back from counts, matches nurbs-plan's CSV setpoints for the same
     program and machine within one count, cycle after cycle;
  2. long-line.ngc with pause, resume, override 0.5 and abort mid-job: seen in the recorded
     targets as a stop standing still, motion again, half the speed, a stop short of the end;
  3. long-line.ngc with a fault injected mid-job into drive 2 (its fault-injection object 0x2002
     written over SDO by python-can): the job ends in `fault` with the EMCY in the status error,
     and the recorded targets stay on the line, no faster than the job, and come to a standstill.

Usage: end_to_end.py --nurbsd B --drive-sim B --nurbs-plan B --client-dir DIR [--domain N]
"""
import argparse
import csv
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
MACHINE = HERE / "gantry-vm.toml"
NAME = "vm-gantry"
HZ = 250
COUNTS = 1000  # counts per mm, every drive of gantry-vm.toml
NODES = (1, 2, 3)

failures = []


def check(ok, what):
    print(("ok     " if ok else "FAILED ") + what, flush=True)
    if not ok:
        failures.append(what)


def read_record(path):
    """node -> [(time_ns, target)] in the order received."""
    out = {n: [] for n in NODES}
    with open(path) as f:
        for row in csv.DictReader(f):
            if row["event"] == "target":
                out[int(row["node"])].append((int(row["time_ns"]), int(row["target_position"])))
    return out


def window(records, t0, t1):
    return [c for t, c in records if t0 <= t <= t1]


def timed_window(records, t0, t1):
    return [(t, c) for t, c in records if t0 <= t <= t1]


def plan_csv(nurbs_plan, program, folder):
    out = folder / (program.stem + ".csv")
    subprocess.run([nurbs_plan, str(program), "--machine", str(MACHINE), "--csv", str(out)], check=True,
                   stdout=subprocess.DEVNULL)
    with open(out) as f:
        rows = list(csv.DictReader(f))
    return {1: [float(r["motor_X"]) for r in rows], 2: [float(r["motor_Y"]) for r in rows],
            3: [float(r["motor_Z"]) for r in rows]}


def best_alignment(received_mm, planned_mm):
    """The offset of the planned sequence in the received one with the smallest worst error."""
    best = (float("inf"), None)
    for offset in range(0, len(received_mm) - len(planned_mm) + 1):
        worst = 0.0
        for k, p in enumerate(planned_mm):
            worst = max(worst, abs(received_mm[offset + k] - p))
            if worst >= best[0]:
                break
        if worst < best[0]:
            best = (worst, offset)
    return best


def speeds(counts):
    """mm/s between consecutive cycles."""
    return [abs(b - a) / COUNTS * HZ for a, b in zip(counts, counts[1:])]


def run_job(client, program, during=None, end_states=("done",), timeout=60):
    """Loads and starts; `during(status)` is called on every status while running. (t0, t1, status)."""
    reply = client.request(NAME, "load", program)
    check(reply.accepted, f"load {program}: {reply.message}")
    t0 = time.monotonic_ns()
    reply = client.request(NAME, "start")
    check(reply.accepted, f"start {program}: {reply.message}")
    deadline = time.monotonic() + timeout
    status = None
    while time.monotonic() < deadline:
        client.poll()
        status = client.latest.get(NAME)
        if status is not None and status.state in end_states:
            break
        if status is not None and during is not None and status.state in ("running", "paused"):
            during(status)
        time.sleep(0.01)
    # `aborted` comes with the command, while the stop still runs: wait for the standstill.
    while time.monotonic() < deadline and status is not None and status.feed_mm_s != 0.0:
        client.poll()
        status = client.latest.get(NAME)
        time.sleep(0.01)
    # The drives have the last targets once the status says so; a little more for the recorder.
    time.sleep(0.3)
    return t0, time.monotonic_ns(), status


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--nurbsd", required=True)
    ap.add_argument("--drive-sim", required=True)
    ap.add_argument("--nurbs-plan", required=True)
    ap.add_argument("--client-dir", required=True, help="tests/integration (nurbsd_dds.py)")
    ap.add_argument("--domain", type=int, default=90)
    args = ap.parse_args()

    sys.path.insert(0, args.client_dir)
    sys.path.insert(0, str(HERE.parent))
    import can
    from vm_processes import as_drives
    from nurbsd_dds import Client, use_loopback
    use_loopback()

    work = Path(tempfile.mkdtemp(prefix="nurbsd-e2e-", dir="/tmp"))
    programs = work / "programs"
    programs.mkdir()
    for p in ("mix.ngc", "long-line.ngc"):
        (programs / p).write_text((HERE / p).read_text())
    record = work / "targets.csv"
    sim_log = open(work / "drive-sim.log", "w")
    daemon_log_path = work / "nurbsd.log"
    daemon_log = open(daemon_log_path, "w")
    sim = subprocess.Popen(as_drives([args.drive_sim, "--bus", "socketcan:vcan0", "--nodes", "1-3", "--record", str(record)]),
                           stdout=sim_log, stderr=subprocess.STDOUT)
    time.sleep(0.5)
    daemon = subprocess.Popen([args.nurbsd, "--machine", str(MACHINE), "--bus", "socketcan:vcan0", "--programs",
                               str(programs), "--domain", str(args.domain),
                               # Inside the test VM on its loopback only; this test is about CAN, not DDS
                               # Security (tests/integration/test_daemon_security.py is).
                               "--insecure"], stdout=daemon_log, stderr=subprocess.STDOUT)
    jobs = {}
    try:
        client = Client(args.domain, name="e2e-python-client")
        client.wait_for([NAME], timeout=60)

        # 1. The whole program as planned.
        jobs["mix"] = run_job(client, "mix.ngc")
        check(jobs["mix"][2].state == "done", f"mix.ngc ends done (state {jobs['mix'][2].state})")

        # 2. Operator actions mid-job.
        marks = {}

        def operate(status):
            if "pause" not in marks and status.progress > 0.10:
                marks["pause"] = client.request(NAME, "pause").accepted
                marks["paused_at"] = time.monotonic()
            elif "resume" not in marks and "paused_at" in marks and time.monotonic() - marks["paused_at"] > 1.0:
                marks["resume"] = client.request(NAME, "resume").accepted
            elif "resume" in marks and "override" not in marks and status.progress > 0.25:
                marks["override"] = client.request(NAME, "override", "0.5").accepted
                marks["override_at"] = time.monotonic()
            elif "override" in marks and "abort" not in marks and time.monotonic() - marks["override_at"] > 1.0:
                marks["abort"] = client.request(NAME, "abort").accepted

        jobs["actions"] = run_job(client, "long-line.ngc", operate, end_states=("aborted", "done"))
        for verb in ("pause", "resume", "override", "abort"):
            check(marks.get(verb) is True, f"{verb} accepted mid-job")
        check(jobs["actions"][2].state == "aborted", f"long-line.ngc ends aborted (state {jobs['actions'][2].state})")
        time.sleep(0.5)
        check(client.request(NAME, "override", "1").accepted, "override back to 1")

        # 3. A drive fault mid-job, injected by an independent CAN node.
        injected = {}
        bus = can.Bus(interface="socketcan", channel="vcan0")

        def inject(status):
            if not injected and status.state == "running" and status.progress > 0.15:
                bus.send(can.Message(arbitration_id=0x602, is_extended_id=False,
                                     data=[0x2B, 0x02, 0x20, 0x00, 0x11, 0x86, 0x00, 0x00]))
                injected["at"] = time.monotonic_ns()

        jobs["fault"] = run_job(client, "long-line.ngc", inject, end_states=("fault",))
        bus.shutdown()
        status = jobs["fault"][2]
        check(status.state == "fault", f"a fault injected into drive 2 mid-job ends in fault (state {status.state})")
        check("node 2" in status.error and "0x8611" in status.error, f"the status error names it: {status.error!r}")
        print(f"status: cycles {status.cycles}, overruns {status.overruns}, max cycle {status.max_cycle_us:.0f} us",
              flush=True)
        check(client.request(NAME, "reset").accepted, "reset after the fault")
    finally:
        daemon.terminate()
        code = daemon.wait(30)
        check(code == 0, f"nurbsd exits 0 on SIGTERM (status {code})")
        sim.terminate()
        sim.wait(30)
        daemon_log.close()
        sim_log.close()
        log = daemon_log_path.read_text()
        for line in log.splitlines():
            if "real-time loop" in line or "fault" in line:
                print("nurbsd: " + line, flush=True)

    received = read_record(record)
    # 1. Targets against nurbs-plan, one count.
    planned = plan_csv(args.nurbs_plan, HERE / "mix.ngc", work)
    t0, t1, _ = jobs["mix"]
    for node in NODES:
        got = [c / COUNTS for c in window(received[node], t0, t1)]
        worst, offset = best_alignment(got, planned[node])
        check(offset is not None and worst <= 1.0 / COUNTS + 1e-12,
              f"node {node}: {len(planned[node])} planned cycles found in {len(got)} received targets, "
              f"worst difference {worst * COUNTS:.3f} counts")
        if offset is not None:
            tail = got[offset + len(planned[node]):]
            check(all(abs(c - planned[node][-1]) < 0.5 / COUNTS for c in tail),
                  f"node {node}: stands at the program's end after it ({len(tail)} cycles)")

    # 2. The operator's actions in what drive 1 (X) received.
    t0, t1, _ = jobs["actions"]
    timed = timed_window(received[1], t0, t1)
    x = [c for _, c in timed]
    v = speeds(x)
    moving = [i for i in range(len(v)) if v[i] > 1.0]
    first_move = moving[0] if moving else 0
    # The pause: the longest standstill after the start, in the VM's own time (an emulated CPU
    # skips cycles, so cycles do not count time here), between two stretches of motion.
    run_start, longest, longest_start, longest_end = None, 0.0, 0, 0
    for i in range(first_move, len(v)):
        if v[i] == 0.0:
            run_start = i if run_start is None else run_start
            held = (timed[i + 1][0] - timed[run_start][0]) / 1e9
            if held > longest:
                longest, longest_start, longest_end = held, run_start, i
        else:
            run_start = None
    check(longest >= 0.7, f"pause: drive 1 stood still for {longest:.2f} s mid-job (1 s asked)")
    after = [s for s in v[longest_end:] if s > 0]
    check(len(after) > HZ // 2, "resume: drive 1 moved again after the pause")
    peak_before = max(v[:longest_start] or [0])
    check(abs(peak_before - 50.0) < 1.0, f"full feed before the pause: {peak_before:.2f} mm/s (50 programmed)")
    # Override 0.5: the last cruise before the abort's stop runs at half the feed.
    cruise = [s for s in v[longest_end:] if abs(s - 25.0) < 0.5]
    check(len(cruise) > HZ // 4, f"override 0.5: {len(cruise) / HZ:.2f} s at 25 mm/s after it")
    check(0 < x[-1] / COUNTS < 150.0, f"abort: stopped at X {x[-1] / COUNTS:.3f} mm, short of the line's end")
    tail = x[-int(0.2 * HZ):]
    check(len(set(tail)) == 1, "abort: standing still at the end")
    for node in (2, 3):
        others = window(received[node], t0, t1)
        check(len(set(others)) == 1, f"node {node}: never left the line (one target throughout)")

    # 3. The fault stop: until the EMCY is in, the drives get the job's targets; then the master holds
    # them where they stand (at most the following error behind) while they brake on their
    # quick-stop ramp. Nothing faster than the job, no jump beyond the following error window,
    # nothing off the line, and a standstill short of the line's end.
    t0, t1, _ = jobs["fault"]
    after = [c for t, c in timed_window(received[1], t0, t1) if t > injected.get("at", t1)]
    steps = [b - a for a, b in zip(after, after[1:])]
    check(bool(steps) and max(steps) <= 50.0 * 1.01 * COUNTS / HZ,
          f"fault: drive 1 never sent faster than the job ({max(steps or [0]) * HZ / COUNTS:.2f} mm/s)")
    check(bool(steps) and min(steps) >= -5 * COUNTS,
          f"fault: no step back beyond the following error window ({min(steps or [0]) / COUNTS:.3f} mm)")
    check(len(after) > 10 and len(set(after[-10:])) == 1 and after[-1] < 150 * COUNTS,
          f"fault: drive 1 came to a standstill at {after[-1] / COUNTS if after else 0:.3f} mm, short of 150 mm")
    for node in (2, 3):
        check(len(set(window(received[node], t0, t1))) == 1, f"fault: node {node} never left the line")

    print(f"{len(failures)} check(s) failed" if failures else "all checks passed", flush=True)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
