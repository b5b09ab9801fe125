#!/usr/bin/env python3
"""In the VM, on vcan0: nurbsd (its CANopen master) and nurbs-drive-sim as separate processes, the
gantry of gantry-vm.toml with a spindle drive (node 5, profile velocity) and a CiA 401 I/O node
(node 6) added, commanded by the independent Cyclone DDS Python client of tests/integration.

  1. mcodes.ngc (T2 M6, S12000 M3, M8, cuts, M0, cuts, M5 M9 M30): the job pauses at M6 and at M0
     with the reason in the status, and no axis target the drives receive moves until resume; the
     spindle's target velocity the drive receives reaches 12000 rpm before the first cut moves, and
     the cut waits the spindle's ramp; the flood output is set, then cleared; the job ends done.
  2. The same program aborted during the first cut: the spindle's target velocity goes to 0.

Usage: mcodes_end_to_end.py --nurbsd B --drive-sim B --client-dir DIR [--domain N]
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
NAME = "vm-gantry"
COUNTS = 1000          # counts per mm of every axis drive
FLOOD_BIT = 1 << 1     # [io].flood below
ACCEL_RPM_S = 12000    # [spindle].accel_rpm_s below: 12000 rpm in 1 s
EXTRA = """
[[tools]]
number = 2
length_mm = 75.0
diameter_mm = 6.0

[spindle]
node = 5
counts_per_rpm = 1
max_rpm = 24000
accel_rpm_s = 12000
at_speed_percent = 2

[io]
node = 6
mist = 0
flood = 1
"""
PROGRAM = """(tool change, spindle, coolant, a program stop)
G21 G90 G17 G54 G64
T2 M6
G43 H2
S12000 M3
G0 X10 Y10 Z-20
M8
F1200
G1 Z-30
G1 X40
M0
G1 Y30
G1 X10
G0 Z-20
M5 M9 M30
"""
failures = []


def check(ok, what):
    print(("ok     " if ok else "FAILED ") + what, flush=True)
    if not ok:
        failures.append(what)


def read_record(path):
    """nurbs-drive-sim --record: one row per event (node, time_ns, target_position, event, detail)."""
    with open(path) as f:
        return list(csv.DictReader(f))


def wait_status(client, predicate, timeout):
    deadline = time.monotonic() + timeout
    status = None
    while time.monotonic() < deadline:
        client.poll()
        status = client.latest.get(NAME)
        if status is not None and predicate(status):
            return status
        time.sleep(0.02)
    return status


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--nurbsd", required=True)
    ap.add_argument("--drive-sim", required=True)
    ap.add_argument("--client-dir", required=True, help="tests/integration (nurbsd_dds.py)")
    ap.add_argument("--domain", type=int, default=91)
    args = ap.parse_args()

    sys.path.insert(0, args.client_dir)
    sys.path.insert(0, str(HERE.parent))
    from nurbsd_dds import Client, use_loopback
    from vm_processes import as_drives, show_logs
    use_loopback()

    work = Path(tempfile.mkdtemp(prefix="nurbsd-mcodes-", dir="/tmp"))
    machine = work / "mill-vm.toml"
    # The planning thread runs 400 ms ahead: under TCG it stalls for tens of ms, and the spindle wait and the
    # stops are long enough that a later feed reaction does not matter here.
    gantry = (HERE / "gantry-vm.toml").read_text().replace("[cycle]\nhz = 250\n", "[cycle]\nhz = 250\nplanner_lead_ms = 400\n")
    assert "planner_lead_ms" in gantry, "gantry-vm.toml's [cycle] changed: update this test"
    machine.write_text(gantry + EXTRA)
    programs = work / "programs"
    programs.mkdir()
    (programs / "mcodes.ngc").write_text(PROGRAM)
    record = work / "record.csv"
    sim_log = open(work / "drive-sim.log", "w")
    daemon_log = open(work / "nurbsd.log", "w")
    sim = subprocess.Popen(as_drives([args.drive_sim, "--bus", "socketcan:vcan0", "--nodes", "1-3,5", "--io-nodes", "6",
                                      "--record", str(record)]),
                           stdout=sim_log, stderr=subprocess.STDOUT)
    time.sleep(0.5)
    daemon = subprocess.Popen([args.nurbsd, "--machine", str(machine), "--bus", "socketcan:vcan0", "--programs",
                               str(programs), "--domain", str(args.domain),
                               # Inside the test VM on its loopback only; this test is about the machine codes
                               # on CAN, not DDS Security (tests/integration/test_daemon_security.py is).
                               "--insecure"], stdout=daemon_log, stderr=subprocess.STDOUT)
    marks = {}
    try:
        client = Client(args.domain, name="mcodes-python-client")
        client.wait_for([NAME], timeout=90)

        # 1. The whole job, resumed at each stop.
        check(client.request(NAME, "load", "mcodes.ngc").accepted, "load mcodes.ngc")
        marks["start"] = time.monotonic_ns()
        check(client.request(NAME, "start").accepted, "start")
        s = wait_status(client, lambda x: x.state == "paused" or x.state == "fault", 60)
        check(s.state == "paused" and s.stop == "change to tool 2 (M6 at line 3)",
              f"paused at the tool change: state {s.state}, stop {s.stop!r}")
        marks["m6"] = time.monotonic_ns()
        time.sleep(1.5)
        marks["m6_resume"] = time.monotonic_ns()
        check(client.request(NAME, "resume").accepted, "resume after M6")
        s = wait_status(client, lambda x: (x.state == "paused" and x.stop.startswith("M0")) or x.state == "fault", 90)
        check(s.state == "paused" and s.stop == "M0 at line 11", f"paused at M0: state {s.state}, stop {s.stop!r}")
        check(s.spindle_direction == "cw" and s.spindle_at_speed and abs(s.spindle_actual_rpm - 12000) < 240,
              f"at M0 the spindle turns at speed: {s.spindle_direction} {s.spindle_actual_rpm:.0f} rpm")
        check(s.flood and s.tool == 2, f"flood on, tool {s.tool} in the spindle")
        marks["m0"] = time.monotonic_ns()
        time.sleep(1.5)
        marks["m0_resume"] = time.monotonic_ns()
        check(client.request(NAME, "resume").accepted, "resume after M0")
        s = wait_status(client, lambda x: x.state in ("done", "fault"), 90)
        check(s.state == "done", f"the job ends done (state {s.state}, error {s.error!r})")
        time.sleep(0.5)
        marks["end"] = time.monotonic_ns()

        # 2. Aborted during the first cut.
        check(client.request(NAME, "load", "mcodes.ngc").accepted, "load again")
        check(client.request(NAME, "start").accepted, "start again")
        wait_status(client, lambda x: x.state == "paused", 60)
        check(client.request(NAME, "resume").accepted, "resume after M6 again")
        s = wait_status(client, lambda x: (x.line == 9 and x.feed_mm_s > 0) or x.state == "fault", 90)
        marks["abort"] = time.monotonic_ns()
        check(client.request(NAME, "abort").accepted, f"abort during the cut (line {s.line})")
        s = wait_status(client, lambda x: x.state == "aborted" and x.spindle_actual_rpm == 0, 60)
        check(s.state == "aborted" and s.spindle_commanded_rpm == 0 and s.spindle_actual_rpm == 0,
              f"aborted, the spindle stopped: {s.spindle_commanded_rpm:.0f} / {s.spindle_actual_rpm:.0f} rpm")
        time.sleep(0.5)
    except BaseException:
        show_logs([("nurbsd", work / "nurbsd.log"), ("nurbs-drive-sim", work / "drive-sim.log")])
        raise
    finally:
        daemon.terminate()
        code = daemon.wait(30)
        check(code == 0, f"nurbsd exits 0 on SIGTERM (status {code})")
        sim.terminate()
        sim.wait(30)
        daemon_log.close()
        sim_log.close()

    rows = read_record(record)
    axes = [r for r in rows if r["event"] == "target" and r["node"] in ("1", "2", "3")]

    def axis_targets(t0, t1):
        return {(r["node"], r["target_position"]) for r in axes if t0 <= int(r["time_ns"]) <= t1}

    def distinct_per_node(t0, t1):
        seen = axis_targets(t0, t1)
        return max((sum(1 for n, _ in seen if n == node) for node in ("1", "2", "3")), default=0)

    # Standing at M6 and at M0: after 0.3 s of settling, one target per axis until the resume.
    for stop in ("m6", "m0"):
        n = distinct_per_node(marks[stop] + 300_000_000, marks[stop + "_resume"])
        check(n == 1, f"no axis target moves while paused at {stop.upper()} ({n} distinct targets on one axis)")

    velocity = [(int(r["time_ns"]), int(r["detail"])) for r in rows if r["node"] == "5" and r["event"] == "target_velocity"]
    first_run = [v for v in velocity if v[0] < marks["end"]]
    at_12000 = [t for t, v in first_run if v == 12000]
    check(bool(at_12000), f"the spindle's target velocity reaches 12000 rpm ({[v for _, v in first_run]})")
    # The first cut: Z from the rapid's end (program -20 + tool 75 = 55 mm) down towards 45 mm. The rapid
    # climbs to 55 mm from below (the machine stands at Z 0 after M6), so the cut is the first target
    # below 55 mm after Z got there.
    z = [(int(r["time_ns"]), int(r["target_position"])) for r in axes if r["node"] == "3"
         and marks["m6_resume"] < int(r["time_ns"]) < marks["m0"]]
    rapid_end = next((t for t, c in z if c >= 55 * COUNTS - 5), None)
    cut = [t for t, c in z if rapid_end is not None and t > rapid_end and c < 55 * COUNTS - 5]
    if at_12000 and cut:
        check(at_12000[0] < cut[0], "12000 rpm is commanded before the first cut moves")
        waited = (cut[0] - at_12000[0]) / 1e9
        check(waited >= 0.9 * 12000 / ACCEL_RPM_S,
              f"the cut waited {waited:.2f} s for the spindle's ramp ({12000 / ACCEL_RPM_S:.2f} s)")
    else:
        check(False, "the first cut is in the recorded targets")
    check(first_run and first_run[-1][1] == 0, "M5 sets the target velocity back to 0")
    outputs = [int(r["detail"]) for r in rows if r["node"] == "6" and r["event"] == "outputs"
               and int(r["time_ns"]) < marks["end"]]
    check(FLOOD_BIT in outputs and outputs[-1] == 0, f"the flood output is set, then cleared ({outputs})")
    after_abort = [v for t, v in velocity if t > marks["abort"]]
    check(after_abort and after_abort[-1] == 0, f"the abort sets the target velocity to 0 ({after_abort})")

    print(f"{len(failures)} failed", flush=True)
    if failures:
        show_logs([("nurbsd", work / "nurbsd.log"), ("nurbs-drive-sim", work / "drive-sim.log")])
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
