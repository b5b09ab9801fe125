#!/usr/bin/env python3
"""In the VM, on vcan0: what the drives do when nurbsd fails, and what nurbsd does when a drive or
its own planner fails. nurbs-drive-sim --record (nodes 1-3) and nurbsd as separate processes,
commanded by the Cyclone DDS Python client of tests/integration; the record (every target, and the
drives' own state changes, heartbeats, EMCY and the motion they make on their own clock) is the
evidence. One VM boot for all of it (an emulated CPU is slow):

  1. nurbsd comes up with the drives disabled; `enable` enables them, `disable` disables them;
  2. each drive fault injected mid-job over SDO (the simulator's 0x2004 quick stop by itself, 0x2006
     position jump, 0x2007 ignore SYNC: no TPDO either) ends in `fault` with the error, stops
     every drive, refuses `start` until `reset`, and `reset` enables nothing;
  3. kill -9 of nurbsd mid-job: every drive leaves Operation enabled within its consumer time
     (0x1016) plus one cycle after nurbsd's last heartbeat, ends in Quick stop active or Switch on
     disabled, and the moving axis decelerates on its quick-stop ramp (0x6085) by its own clock;
  4. nurbsd restarted after the kill -9 says so in its status and enables or moves nothing until told;
  5. SIGSTOP of that nurbsd mid-job: the same as 3; after SIGCONT nothing moves again;
  6. a third nurbsd, whose planner throws mid-job (test hook): fault, every drive stopped (a daemon
     of its own, so that the throw cannot race the SIGSTOP of 5);
(A hung planning thread, the watchdog's case, is tested in-process: tests/tools/nurbsd/ExecutorFailSafeTest.cpp.)

Detection times are printed ("measured: ...").

Usage: failsafe.py --nurbsd B --drive-sim B --client-dir DIR [--domain N]
"""
import argparse
import csv
import os
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
MACHINE = HERE / "failsafe-vm.toml"
PROGRAM = HERE.parent / "daemon" / "long-line.ngc"
NAME = "vm-failsafe"
HZ = 250
CYCLE_MS = 1000 / HZ
CONSUMER_MS = 1000  # [bus] master_heartbeat_timeout_ms
NODES = (1, 2, 3)
FEED_MM_S = 50  # long-line.ngc
QUICK_STOP_DECELERATION = 200_000  # counts/s^2 written to node 1's 0x6085: a ramp the record can show

failures = []
measured = []


def check(ok, what):
    print(("ok     " if ok else "FAILED ") + what, flush=True)
    if not ok:
        failures.append(what)
    return ok


def measure(what):
    print("measured: " + what, flush=True)
    measured.append(what)


class Record:
    """nurbs-drive-sim --record's CSV, parsed as it grows: read whole for every check, its rows (every target
    of every drive, 750 a second) took the emulated CPU minutes by the third fault, and from the drives."""

    def __init__(self, path):
        self.path = path
        self.file = None
        self.header = None
        self.partial = ""
        self.rows_so_far = []

    def rows(self):
        if self.file is None:
            self.file = open(self.path)
        lines = (self.partial + self.file.read()).split("\n")
        self.partial = lines.pop()  # a row the simulator is still writing
        if self.header is None and lines:
            self.header = next(csv.reader([lines.pop(0)]))
        for r in csv.DictReader(lines, fieldnames=self.header):
            self.rows_so_far.append(dict(r, node=int(r["node"]), time_ns=int(r["time_ns"]),
                                         position_actual=int(r["position_actual"]),
                                         target_position=int(r["target_position"]),
                                         statusword=int(r["statusword"], 16)))
        return self.rows_so_far


records = {}


def read_record(path):
    """Every row of the record so far (one Record per path)."""
    return records.setdefault(path, Record(path)).rows()


def states_after(rows, node, t0):
    return [(r["time_ns"], r["detail"]) for r in rows if r["node"] == node and r["event"] == "state" and r["time_ns"] >= t0]


def enabled_rows_after(rows, t0):
    return [r for r in rows if r["event"] == "state" and r["detail"] == "Operation enabled" and r["time_ns"] >= t0]


class Sdo:
    """Expedited SDO downloads from an independent node (python-can), for the simulator's fault objects."""

    def __init__(self, can):
        self.bus = can.Bus(interface="socketcan", channel="vcan0")
        self.can = can

    def write(self, node, index, value, size):
        command = {1: 0x2F, 2: 0x2B, 4: 0x23}[size]
        data = [command, index & 0xFF, index >> 8, 0] + list(int(value).to_bytes(4, "little", signed=value < 0))
        self.bus.send(self.can.Message(arbitration_id=0x600 + node, is_extended_id=False, data=data))
        time.sleep(0.05)

    def nmt(self, command, node):
        self.bus.send(self.can.Message(arbitration_id=0x000, is_extended_id=False, data=[command, node]))
        time.sleep(0.05)

    def close(self):
        self.bus.shutdown()


class Nurbsd:
    def __init__(self, binary, programs, domain, work, tag, env_extra=None):
        env = dict(os.environ, NURBSD_STATE_DIR=str(work / "state"), **(env_extra or {}))
        self.tag = tag
        self.log_path = work / f"nurbsd-{tag}.log"
        self.log = open(self.log_path, "w")
        self.started_ns = time.monotonic_ns()
        self.process = subprocess.Popen([binary, "--machine", str(MACHINE), "--bus", "socketcan:vcan0", "--programs",
                                         str(programs), "--domain", str(domain),
                                         # Inside the test VM on its loopback only; this test is about the
                                         # fail-safe on CAN, not DDS Security (tests/integration/
                                         # test_daemon_security.py is).
                                         "--insecure"], stdout=self.log, stderr=subprocess.STDOUT, env=env)

    def text(self):
        self.log.flush()
        return self.log_path.read_text()

    def signal(self, sig):
        self.process.send_signal(sig)

    def end(self):
        if self.process.poll() is None:
            self.process.kill()
        self.process.wait(30)
        self.log.close()


def request(client, verb, argument=""):
    # The emulated CPU on a loaded host plans a LOAD's dry run slowly: a minute for any answer.
    return client.request(NAME, verb, argument, timeout=60)


def status(client):
    client.poll()
    return client.latest.get(NAME)


def start_job(client):
    check(request(client, "load", PROGRAM.name).accepted, "load long-line.ngc")
    reply = request(client, "start")
    check(reply.accepted, f"start: {reply.message}")
    return time.monotonic_ns()


def wait_progress(client, progress, timeout=30):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        s = status(client)
        if s is not None and s.state == "running" and s.progress >= progress:
            return s
        if s is not None and s.state == "fault":
            return s
        time.sleep(0.005)
    return status(client)


def wait_cruise(client, timeout=30):
    """Until the job moves at its programmed feed (long-line.ngc's F3000): a kill there gives the drives'
    own ramp something to brake from (at a given progress the job may stand at the line's far end)."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        s = status(client)
        # At the feed with 50 mm of its line left (line 3: X to 150, line 4: back to 0), not braking for its end.
        ahead = None if s is None else 150 - s.position[0] if s.line == 3 else s.position[0] if s.line == 4 else 0
        if s is not None and (s.state == "fault" or (s.state == "running" and s.feed_mm_s >= 0.9 * FEED_MM_S
                                                     and ahead >= 50)):
            return s
        time.sleep(0.005)
    return status(client)


def wait_fault(client, timeout=15):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        s = status(client)
        if s is not None and s.state == "fault":
            return s, time.monotonic_ns()
        time.sleep(0.002)
    return status(client), None


def wait_restarted(client, timeout=120):
    """The status of a daemon started after another was killed: idle, and it says it was restarted
    (the killed one's last status, still the latest until then, is neither)."""
    deadline = time.monotonic() + timeout
    s = None
    while time.monotonic() < deadline:
        s = status(client)
        if s is not None and s.state == "idle" and "restarted" in s.error:
            return s
        time.sleep(0.05)
    return s


def check_stopped_and_latched(client, record, t_fault, what):
    """Every drive out of Operation enabled after the fault; start refused; reset enables nothing."""
    time.sleep(1.5)
    rows = read_record(record)
    for node in NODES:
        last = [s for _, s in states_after(rows, node, 0)]
        check(bool(last) and last[-1] != "Operation enabled",
              f"{what}: node {node} stopped (last state {last[-1] if last else None})")
    reply = request(client, "start")
    check(not reply.accepted and "reset first" in reply.message, f"{what}: start refused in fault ({reply.message})")
    reply = request(client, "enable")
    check(not reply.accepted, f"{what}: enable refused in fault ({reply.message})")


def reset_and_check_nothing_enables(client, record, what):
    reply = request(client, "reset")
    check(reply.accepted, f"{what}: reset accepted ({reply.message})")
    t_reset = time.monotonic_ns()
    time.sleep(1.0)
    s = status(client)
    check(s.state == "idle", f"{what}: idle after reset ({s.state})")
    check(not enabled_rows_after(read_record(record), t_reset), f"{what}: no drive enabled after reset")


def kill_analysis(record, t_signal, what):
    """Every drive leaves Operation enabled within consumer time + 1 cycle of the master's last heartbeat."""
    rows = read_record(record)
    worst = 0.0
    for node in NODES:
        beats = [r["time_ns"] for r in rows if r["node"] == node and r["event"] == "heartbeat" and r["time_ns"] <= t_signal + 200_000_000]
        left = [(t, s) for t, s in states_after(rows, node, t_signal) if s != "Operation enabled"]
        lost = [r for r in rows if r["node"] == node and r["event"] == "heartbeat_lost" and r["time_ns"] >= t_signal]
        if not check(bool(beats) and bool(left) and bool(lost), f"{what}: node {node} saw the heartbeat stop and left Operation enabled"):
            continue
        after_ms = (left[0][0] - beats[-1]) / 1e6
        worst = max(worst, after_ms)
        check(after_ms <= CONSUMER_MS + CYCLE_MS,
              f"{what}: node {node} left Operation enabled {after_ms:.1f} ms after nurbsd's last heartbeat "
              f"(consumer {CONSUMER_MS} ms + one {CYCLE_MS:.0f} ms cycle)")
        final = [s for _, s in states_after(rows, node, t_signal)][-1]
        check(final in ("Quick stop active", "Switch on disabled"), f"{what}: node {node} ends in {final}")
    measure(f"{what}: drives out of Operation enabled at most {worst:.1f} ms after nurbsd's last heartbeat "
            f"(consumer time {CONSUMER_MS} ms)")
    # The moving axis brakes on its ramp: positions after the quick stop, by the drive's own clock.
    ramp = [(r["time_ns"], r["position_actual"]) for r in rows
            if r["node"] == 1 and r["time_ns"] >= t_signal and r["event"] in ("state", "motion")]
    steps = [(p1 - p0) / ((t1 - t0) / 1e9) for (t0, p0), (t1, p1) in zip(ramp, ramp[1:]) if t1 > t0]
    moving = [abs(v) for v in steps]
    decelerating = all(b <= a * 1.05 + 500 for a, b in zip(moving, moving[1:]))
    final = [s for _, s in states_after(rows, 1, t_signal)]
    check(len(moving) > 10 and decelerating and moving[-1] < 0.2 * moving[0] and final[-1:] == ["Switch on disabled"],
          f"{what}: node 1 decelerated on its ramp to a standstill ({len(moving)} samples by its own clock, "
          f"{moving[0] if moving else 0:.0f} -> {moving[-1] if moving else 0:.0f} counts/s, then {final[-1:]})")
    if ramp:
        travelled = abs(ramp[-1][1] - ramp[0][1])
        measure(f"{what}: node 1 braked over {travelled} counts after leaving Operation enabled")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--nurbsd", required=True)
    ap.add_argument("--drive-sim", required=True)
    ap.add_argument("--client-dir", required=True, help="tests/integration (nurbsd_dds.py)")
    ap.add_argument("--domain", type=int, default=91)
    args = ap.parse_args()

    sys.path.insert(0, args.client_dir)
    sys.path.insert(0, str(HERE.parent))
    import can
    from vm_processes import as_drives, show_logs
    from nurbsd_dds import Client, use_loopback
    use_loopback()

    work = Path(tempfile.mkdtemp(prefix="nurbsd-failsafe-", dir="/tmp"))
    (work / "state").mkdir()
    programs = work / "programs"
    programs.mkdir()
    (programs / PROGRAM.name).write_text(PROGRAM.read_text())
    record = work / "record.csv"
    sim_log = open(work / "drive-sim.log", "w")
    sim = subprocess.Popen(as_drives([args.drive_sim, "--bus", "socketcan:vcan0", "--nodes", "1-3", "--record", str(record)]),
                           stdout=sim_log, stderr=subprocess.STDOUT)
    time.sleep(0.5)
    sdo = Sdo(can)
    daemons = []
    client = None
    try:
        client = Client(args.domain, name="failsafe-client")

        # 1. Up with the drives disabled.
        first = Nurbsd(args.nurbsd, programs, args.domain, work, "first")
        daemons.append(first)
        client.wait_for([NAME], timeout=120)
        time.sleep(1.0)
        s = status(client)
        check(s.state == "idle" and s.error == "", f"first start: idle, no notice ({s.state}, {s.error!r})")
        check(not enabled_rows_after(read_record(record), first.started_ns), "first start: no drive enabled")
        reply = request(client, "enable")
        check(reply.accepted, f"enable: {reply.message}")
        time.sleep(0.5)
        check(len({r["node"] for r in enabled_rows_after(read_record(record), first.started_ns)}) == 3,
              "enable: every drive in Operation enabled")
        check(request(client, "disable").accepted, "disable accepted")

        # 2. Drive faults mid-job.
        faults = [
            ("drive quick-stops by itself", 2, 0x2004, 1, 1, "left Operation enabled"),
            ("position actual jumps", 1, 0x2006, 100_000, 4, "implausible position"),
            ("drive ignores SYNC", 2, 0x2007, 1, 1, "no TPDO"),
        ]
        for what, node, index, value, size, text in faults:
            start_job(client)
            s = wait_progress(client, 0.12)
            t_inject = time.monotonic_ns()
            sdo.write(node, index, value, size)
            s, t_seen = wait_fault(client)
            if not check(t_seen is not None, f"{what}: job in fault"):
                continue
            measure(f"{what} (node {node}): fault in the status {(t_seen - t_inject) / 1e6:.0f} ms after the "
                    f"injection (SDO, DDS and the 25 Hz status included): {s.error}")
            check(text in s.error and f"node {node}" in s.error, f"{what}: the error says so: {s.error!r}")
            check_stopped_and_latched(client, record, t_seen, what)
            # The drive is healthy again (nurbsd sent a silent drive NMT Stop: it serves SDO from
            # Pre-operational); the fault stays latched until reset.
            sdo.nmt(0x80, node)
            sdo.write(node, index, 0, size)
            time.sleep(0.3)
            reset_and_check_nothing_enables(client, record, what)

        # 3. kill -9 mid-job.
        sdo.write(1, 0x6085, QUICK_STOP_DECELERATION, 4)
        start_job(client)
        wait_cruise(client)
        t_kill = time.monotonic_ns()
        first.signal(signal.SIGKILL)
        first.end()
        time.sleep(3.0)
        kill_analysis(record, t_kill, "kill -9")

        # 4. Restarted after the crash: says so, enables and moves nothing until told.
        second = Nurbsd(args.nurbsd, programs, args.domain, work, "second")
        daemons.append(second)
        s = wait_restarted(client)
        check(s is not None and s.state == "idle" and "restarted after nurbsd died" in s.error,
              f"restart after kill -9: idle, the status says so ({s.state if s else None}, {s.error if s else None!r})")
        check("restarted after nurbsd died" in second.text(), "restart after kill -9: the log says so")
        time.sleep(2.0)
        rows = read_record(record)
        check(not enabled_rows_after(rows, second.started_ns), "restart: no drive enabled until told")
        for node in NODES:
            targets = {r["target_position"] for r in rows if r["node"] == node and r["event"] == "target"
                       and r["time_ns"] >= second.started_ns}
            actual = {r["position_actual"] for r in rows if r["node"] == node and r["time_ns"] >= second.started_ns}
            check(len(targets) <= 1 and len(actual) <= 1,
                  f"restart: node {node} held still (targets {sorted(targets)[:3]}, positions {sorted(actual)[:3]})")

        # 5. SIGSTOP mid-job (a hung daemon), then SIGCONT: the drives stopped and stay stopped.
        start_job(client)
        wait_cruise(client)
        t_stop = time.monotonic_ns()
        second.signal(signal.SIGSTOP)
        time.sleep(3.0)
        kill_analysis(record, t_stop, "SIGSTOP")
        t_cont = time.monotonic_ns()
        second.signal(signal.SIGCONT)
        time.sleep(2.0)
        check(not enabled_rows_after(read_record(record), t_cont), "SIGCONT: nothing enabled again")
        s = status(client)
        check(s is not None and s.state == "fault", f"SIGCONT: nurbsd in fault ({s.state if s else None}: "
                                                    f"{s.error if s else None})")
        second.signal(signal.SIGKILL)
        second.end()

        # 6. The planner throws mid-job (test hook, at 2.0 s of the 3 s job's plan time).
        third = Nurbsd(args.nurbsd, programs, args.domain, work, "third", {"NURBSD_TEST_PLANNER_FAULT": "throw@2.0"})
        daemons.append(third)
        s = wait_restarted(client)
        check(s is not None and s.state == "idle", f"third start: idle ({s.state if s else None}, {s.error if s else None!r})")
        t_start = start_job(client)
        s, t_seen = wait_fault(client)
        check(t_seen is not None and "planner failed" in s.error and "injected planner failure" in s.error,
              f"planner exception: fault with the error ({s.error if s else None!r})")
        if t_seen:
            measure(f"planner exception at 2.0 s of plan time: fault in the status {(t_seen - t_start) / 1e6:.0f} ms "
                    f"after start")
        check_stopped_and_latched(client, record, t_seen or 0, "planner exception")
        reset_and_check_nothing_enables(client, record, "planner exception")
        third.signal(signal.SIGKILL)
        third.end()

    finally:
        for d in daemons:
            d.end()
        sdo.close()
        sim.terminate()
        sim.wait(30)
        sim_log.close()
        if failures or sys.exc_info()[0] is not None:
            show_logs([(f"nurbsd ({d.tag})", d.log_path) for d in daemons] + [("nurbs-drive-sim", work / "drive-sim.log")])
        else:
            for d in daemons:
                for line in d.log_path.read_text().splitlines():
                    if "fault" in line or "restarted" in line or "TEST HOOK" in line:
                        print(f"nurbsd ({d.tag}): {line}", flush=True)

    print("\n".join(["", "measured detection times:"] + measured), flush=True)
    print(f"{len(failures)} check(s) failed" if failures else "all checks passed", flush=True)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
