#!/usr/bin/env python3
"""In the VM, on vcan0: the operator's verbs on nurbsd (its CANopen master) against nurbs-drive-sim,
with candump recording every frame, driven by nurbsctl and the independent Cyclone DDS client.

  0. homing (required by the machine file): MDI refused until homed; `nurbsctl home` runs each drive's
     CiA 402 homing mode (limit-switch method 17 to nurbs-drive-sim's switch) in the file's order, Z first;
  1. a continuous jog of X for 1 s: when the keep-alive stops, X stops on the jerk-limited ramp;
     the stop distance measured in the RPDO targets equals the ramp's, v T / 2;
  2. a jog into X's soft limit (150 mm) stops there: the last target is the limit's count and the
     status position the limit to 1e-6 mm; a jog further is refused;
  3. an MDI line moves the machine where it says;
  4. a program run from line 4 after an approach: its targets from line 4 on equal the full run's;
  5. an e-stop mid-move: every drive reports quick stop active within 2 cycles of the RPDO that
     carried it (counted in SYNCs on the bus);
  6. bad arguments are refused with the reason while nothing moves.

Usage: operator.py --nurbsd B --nurbsctl B --drive-sim B --client-dir DIR [--domain N]
"""
import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
MACHINE = HERE / "operator-vm.toml"
NAME = "vm-gantry-operator"
HZ = 250
COUNTS = 1000
NODES = (1, 2, 3)
PATH_ACCEL, PATH_JERK = 1000.0, 20000.0  # gantry-vm.toml [path]
SOFT_MAX_X = 150.0

failures = []


def check(ok, what):
    print(("ok     " if ok else "FAILED ") + what, flush=True)
    if not ok:
        failures.append(what)


class BusLog:
    """candump -L's log as frames [(kind, node, a, b)] in bus order: ('sync',), ('rpdo', node, controlword, target),
    ('tpdo', node, statusword, pos), ('sdo', node, index << 8 | subindex, value) of an expedited download,
    ('heartbeat', node, time_s, state).
    Parsed as it grows: the whole log (1750 frames a second) read again for every question took the emulated
    CPU from the daemon and the drives for seconds (a drive's heartbeat missed by 750 ms)."""

    def __init__(self, path):
        self.path = path
        self.file = None
        self.partial = ""
        self.frames_so_far = []

    def frames(self):
        if self.file is None:
            self.file = open(self.path)
        lines = (self.partial + self.file.read()).split("\n")
        self.partial = lines.pop()  # a line candump is still writing
        for line in lines:
            frame = self.parse(line)
            if frame:
                self.frames_so_far.append(frame)
        return self.frames_so_far

    @staticmethod
    def parse(line):
        parts = line.split()
        if len(parts) < 3 or "#" not in parts[2]:
            return None
        ident, data = parts[2].split("#", 1)
        ident = int(ident, 16)
        raw = bytes.fromhex(data) if data else b""
        if ident == 0x080:
            return ("sync", 0, 0, 0)
        if 0x200 < ident < 0x280 and len(raw) >= 6:
            return ("rpdo", ident - 0x200, int.from_bytes(raw[0:2], "little"), int.from_bytes(raw[2:6], "little", signed=True))
        if 0x180 < ident < 0x200 and len(raw) >= 6:
            return ("tpdo", ident - 0x180, int.from_bytes(raw[0:2], "little"), int.from_bytes(raw[2:6], "little", signed=True))
        if 0x700 < ident < 0x780 and len(raw) == 1:
            return ("heartbeat", ident - 0x700, float(parts[0].strip("()")), raw[0])
        if 0x600 < ident < 0x680 and len(raw) >= 8 and raw[0] in (0x2F, 0x2B, 0x23):
            return ("sdo", ident - 0x600, int.from_bytes(raw[1:3], "little") << 8 | raw[3],
                    int.from_bytes(raw[4:8], "little", signed=True))
        return None


def targets(frames, node):
    return [f[3] for f in frames if f[0] == "rpdo" and f[1] == node]


def stop_distance(x_counts, v):
    """Measured and expected stop distance of a jog moving at v (mm/s) in one direction: the half-speed
    crossing of the stop is the middle of the ramp (point-symmetric S-curve)."""
    # A target repeated while moving is a cycle the planner did not fill in time (an emulated CPU):
    # one setpoint, one target.
    x = [c / COUNTS for k, c in enumerate(x_counts) if k == 0 or c != x_counts[k - 1]]
    w = 5

    def speed(k):
        return abs(x[k] - x[k - w]) * HZ / w

    cruise = half = None
    for k in range(w, len(x)):
        if abs(speed(k) - v) < 0.2:
            cruise = k
        if cruise is not None and half is None and speed(k) < v / 2:
            half = k
    if cruise is None or half is None:
        return None, None
    frac = (speed(half - 1) - v / 2) / (speed(half - 1) - speed(half))
    k_half = half - 1 + frac - w / 2
    T = v / PATH_ACCEL + PATH_ACCEL / PATH_JERK if v >= PATH_ACCEL ** 2 / PATH_JERK else 2 * (v / PATH_JERK) ** 0.5
    start_k = k_half - T / 2 * HZ
    direction = 1 if x[cruise] > x[cruise - w] else -1
    x_start = x[cruise] + direction * v * (start_k - cruise) / HZ
    return abs(x[-1] - x_start), v * T / 2


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--nurbsd", required=True)
    ap.add_argument("--nurbsctl", required=True)
    ap.add_argument("--drive-sim", required=True)
    ap.add_argument("--client-dir", required=True, help="tests/integration (nurbsd_dds.py)")
    ap.add_argument("--domain", type=int, default=91)
    args = ap.parse_args()

    sys.path.insert(0, args.client_dir)
    sys.path.insert(0, str(HERE.parent))
    from nurbsd_dds import Client, use_loopback
    from vm_processes import as_drives, show_logs
    use_loopback()

    work = Path(tempfile.mkdtemp(prefix="nurbsd-operator-", dir="/tmp"))
    programs = work / "programs"
    programs.mkdir()
    (programs / "steps.ngc").write_text("G21 G90 G17 G54 G61\nG1 X10 Y0 Z0 F1200\nG1 X30 Y5\nG1 X30 Y25\nG1 X5 Y25\nM2\n")
    (programs / "long-line.ngc").write_text((HERE / "long-line.ngc").read_text())
    # For the e-stop: still moving (12 s) when nurbsctl, starting under TCG for seconds, sends it.
    (programs / "slow-line.ngc").write_text("G21 G90 G17 G54 G64\nG1 X140 Y10 Z0 F600\nM2\n")
    dump_path = work / "bus.log"
    # A socket buffer of 16 MB (some 100 000 frames): candump held up by the emulated CPU for a second
    # overflowed the default one and dropped frames (a full run's corner target went missing).
    dump = subprocess.Popen(["candump", "-L", "-r", str(16 << 20), "vcan0"], stdout=open(dump_path, "w"),
                            stderr=subprocess.STDOUT)
    sim_log = open(work / "drive-sim.log", "w")
    daemon_log_path = work / "nurbsd.log"
    daemon_log = open(daemon_log_path, "w")
    switches = [a for node in NODES for a in ("--negative-limit-switch", f"{node}:-2000")]  # operator-vm.toml [homing]
    sim = subprocess.Popen(as_drives([args.drive_sim, "--bus", "socketcan:vcan0", "--nodes", "1-3", *switches]), stdout=sim_log,
                           stderr=subprocess.STDOUT)
    time.sleep(0.5)
    daemon = subprocess.Popen([args.nurbsd, "--machine", str(MACHINE), "--bus", "socketcan:vcan0", "--programs",
                               str(programs), "--domain", str(args.domain),
                               # Inside the test VM on its loopback only; this test is about the operator's verbs
                               # on CAN, not DDS Security (tests/integration/test_daemon_security.py is).
                               "--insecure"], stdout=daemon_log, stderr=subprocess.STDOUT)
    env = dict(os.environ)

    def ctl(*a):
        r = subprocess.run([args.nurbsctl, "--domain", str(args.domain), "--machine", NAME, "--timeout", "30",
                            "--insecure", *a],  # as the daemon
                           capture_output=True, text=True, timeout=120, env=env)
        return r

    bus_log = BusLog(dump_path)

    def frames_since(mark):
        return bus_log.frames()[mark:]

    def mark():
        time.sleep(0.3)
        return len(bus_log.frames())

    states = {"idle", "loaded", "running", "paused", "done", "aborted", "fault", "jogging", "mdi", "homing"}
    try:
        client = Client(args.domain, name="operator-python-client")
        client.wait_for([NAME], timeout=90)

        def rest():
            deadline = time.monotonic() + 60
            while time.monotonic() < deadline:
                s = client.wait_state(NAME, states, timeout=60)
                if s.state not in ("jogging", "mdi", "running", "homing") and s.feed_mm_s == 0.0:
                    return s
                time.sleep(0.05)
            return s

        # 0. Homing (the machine file requires it): MDI and start refused until homed; `nurbsctl home` puts
        # each drive in homing mode (0x6060 = 6) in the machine file's order, Z first, and each runs its
        # limit-switch method down to its switch and back to the edge, which reads 0.
        s = rest()
        check((s.homed, s.not_homed) == ("", "X,Y,Z"), f"at power-on nothing is homed ({s.homed!r}, not {s.not_homed!r})")
        reply = client.request(NAME, "mdi", "G91 G1 X1 F600", timeout=30)
        check(not reply.accepted and "home first" in reply.message, f"mdi refused until homed: {reply.message}")
        m = mark()
        r = ctl("home")
        check(r.returncode == 0, f"nurbsctl home exits 0 ({(r.stdout + r.stderr).strip().splitlines()[-1:]})")
        s = rest()
        check((s.homed, s.not_homed) == ("X,Y,Z", ""), f"homed {s.homed!r}, not homed {s.not_homed!r}")
        check(all(-1e-3 <= q < 0.05 for q in s.joints), f"every joint at its home, off its switch: {list(s.joints)}")
        frames = frames_since(m)
        homing = [f[1] for f in frames if f[0] == "sdo" and f[2] == 0x606000 and f[3] == 6]
        check(homing == [3, 1, 2], f"homing mode set on nodes {homing} (the order Z, X, Y is nodes 3, 1, 2)")
        for node in NODES:
            lowest = min((f[3] for f in frames if f[0] == "tpdo" and f[1] == node), default=None)
            check(lowest is not None and lowest <= -1900,
                  f"node {node} went down to its switch at -2000 counts (lowest position {lowest})")
        # Homed, each joint stands off its switch by the drive's zero-speed stop (16 um here): back to the
        # program's start, where the full run below starts as after power-on.
        r = ctl("mdi", "G90 G0 X0 Y0 Z0")
        s = rest()
        check(r.returncode == 0 and all(abs(q) < 1e-6 for q in s.joints), f"mdi G0 to the program's start: {list(s.joints)}")

        # 6. Bad arguments, from rest: refused with the reason, nothing moves.
        before = rest().position
        for verb, argument, reason in (("jog", "Q 10", "unknown axis 'Q'"), ("jog", "X nan", "finite"),
                                       ("jog", "X 10 1000", "beyond its soft limit"),
                                       ("mdi", "G1 X10 F600 | G1 Q5", "mdi:2:"), ("start", "4", "no program")):
            reply = client.request(NAME, verb, argument, timeout=30)
            check(not reply.accepted and reason in reply.message, f"{verb} '{argument}' refused: {reply.message}")
        time.sleep(0.5)
        check(list(rest().position) == list(before), "nothing moved")

        # 4. Run from line 4 against the full run (from the program start, where the machine stands after boot).
        m = mark()
        r = ctl("run", "steps.ngc")
        check(r.returncode == 0, f"full run of steps.ngc ({r.stdout.strip().splitlines()[-1:]})")
        full = {n: targets(frames_since(m), n) for n in (1, 2)}
        client.request(NAME, "reset", timeout=30)
        ctl("mdi", "G90 G0 X50 Y40")
        rest()
        reply = client.request(NAME, "load", "steps.ngc", timeout=30)
        reply = client.request(NAME, "start", "4 check", timeout=30)
        check(reply.accepted and "approach up to Z" in reply.message, f"start 4 check: {reply.message}")
        m = mark()
        reply = client.request(NAME, "start", "4", timeout=30)
        check(reply.accepted, f"start 4: {reply.message}")
        client.wait_state(NAME, {"done", "fault"}, timeout=120)
        rest()
        resumed = {n: targets(frames_since(m), n) for n in (1, 2)}

        def from_line4(seq_x, seq_y):
            # From the last cycle standing at (30, 5) before moving on to (30, 25); a target held for a
            # cycle the planner did not fill (an emulated CPU) is one target.
            k = max((i for i in range(len(seq_x)) if seq_x[i] == 30000 and seq_y[i] == 5000), default=None)
            if k is None:
                return []
            out = []
            for p in zip(seq_x[k:], seq_y[k:]):
                if not out or out[-1] != p:
                    out.append(p)
            return out

        a, b = from_line4(full[1], full[2]), from_line4(resumed[1], resumed[2])
        n = min(len(a), len(b))
        worst = max(max(abs(p[0] - q[0]), abs(p[1] - q[1])) for p, q in zip(a[:n], b[:n])) if n else None
        check(n > HZ // 2 and len(a) == len(b) and worst == 0,
              f"from line 4: {len(b)} resumed targets against {len(a)} of the full run, worst difference {worst} counts")

        # 1. Continuous jog, dead-man.
        m = mark()
        r = ctl("jog", "X", "40", "--for", "1.0")
        check(r.returncode == 0, f"nurbsctl jog X 40 --for 1 exits 0 ({r.stderr.strip()})")
        rest()
        time.sleep(0.3)
        x = targets(frames_since(m), 1)
        measured, expected = stop_distance(x, 40.0)
        check(measured is not None and abs(measured - expected) < 0.02,
              f"dead-man stop: {measured if measured is None else round(measured, 4)} mm, the ramp's "
              f"{expected if expected is None else round(expected, 4)} mm")

        # 2. Into the soft limit.
        at = rest().position[0]
        r = ctl("jog", "X", "60", "--distance", f"{SOFT_MAX_X - 10 - at:.6f}")
        check(r.returncode == 0, f"jog to X 140 ({r.stderr.strip()})")
        m = mark()
        r = ctl("jog", "X", "30", "--for", "3")
        check(r.returncode == 0, f"jog X 30 into the soft limit exits 0 ({r.stderr.strip()})")
        s = rest()
        x = targets(frames_since(m), 1)
        check(bool(x) and x[-1] == SOFT_MAX_X * COUNTS, f"stopped at the soft limit: last target {x[-1] if x else None} counts")
        check(abs(s.position[0] - SOFT_MAX_X) < 1e-6, f"status X {s.position[0]:.9f} mm (limit {SOFT_MAX_X})")
        steps = [b - a for a, b in zip(x, x[1:])]
        check(bool(steps) and min(steps) >= 0 and max(steps) <= 30.0 * COUNTS / HZ + 1,
              "smoothly: never back, never faster than the jog")
        reply = client.request(NAME, "jog", "X 10 1", timeout=30)
        check(not reply.accepted and "soft limit" in reply.message, f"further is refused: {reply.message}")

        # 3. MDI.
        r = ctl("mdi", "G90 G1 X20 Y10 F1200")
        s = rest()
        check(r.returncode == 0 and abs(s.position[0] - 20) < 1e-6 and abs(s.position[1] - 10) < 1e-6,
              f"mdi G90 G1 X20 Y10: at ({s.position[0]:.6f}, {s.position[1]:.6f})")

        # 5. E-stop mid-move.
        client.request(NAME, "load", "slow-line.ngc", timeout=30)
        client.request(NAME, "start", timeout=30)
        client.wait_state(NAME, {"running"}, timeout=30)
        time.sleep(1.0)
        m = mark()
        r = ctl("estop")
        client.poll()
        before_stop = [st for _, st, _ in client.status_log[-50:]]
        check("running" in before_stop, f"e-stop mid-move (the states before it: {sorted(set(before_stop))})")
        s = client.wait_state(NAME, {"fault"}, timeout=30)
        check(r.returncode == 0 and s.error == "e-stop", f"estop: state {s.state}, error {s.error!r}")
        time.sleep(0.5)
        frames = frames_since(m)
        syncs = 0
        sent = stopped = None
        rpdo, tpdo = {}, {}
        for f in frames:
            if f[0] == "sync":
                syncs += 1
                rpdo, tpdo = {}, {}
                continue
            if f[0] not in ("rpdo", "tpdo"):
                continue
            (rpdo if f[0] == "rpdo" else tpdo)[f[1]] = f[2]
            if sent is None and len(rpdo) == 3 and all((cw & 0x6) == 0x2 for cw in rpdo.values()):
                sent = syncs
            # Quick stop active, or Switch on disabled where 0x605A = 2 (the machine's) ends it: at once for
            # a drive at standstill (Y and Z here).
            if sent is not None and stopped is None and len(tpdo) == 3 and all(
                    (sw & 0x6F) == 0x07 or (sw & 0x4F) == 0x40 for sw in tpdo.values()):
                stopped = syncs
        check(sent is not None and stopped is not None and stopped - sent <= 2,
              f"e-stop: every drive quick-stopped {None if stopped is None else stopped - sent} cycle(s) "
              f"after the RPDO that carried it")
        for verb in ("start", "mdi"):
            check(not client.request(NAME, verb, "G1 X1" if verb == "mdi" else "", timeout=30).accepted,
                  f"{verb} refused in fault")
        check(client.request(NAME, "reset", timeout=60).accepted, "reset after the e-stop")
    finally:
        daemon.terminate()
        code = daemon.wait(30)
        check(code == 0, f"nurbsd exits 0 on SIGTERM (status {code})")
        sim.terminate()
        sim.wait(30)
        dump.terminate()
        dump.wait(10)
        daemon_log.close()
        sim_log.close()
        if failures or sys.exc_info()[0] is not None:
            show_logs([("nurbsd", daemon_log_path), ("nurbs-drive-sim", work / "drive-sim.log")])
            # A heartbeat fault: whether the drives sent late or the daemon did not hear them.
            for node in (*NODES, 127):
                beats = [f[2] for f in bus_log.frames() if f[0] == "heartbeat" and f[1] == node]
                gaps = sorted(((b - a, a) for a, b in zip(beats, beats[1:])), reverse=True)[:3]
                print(f"bus: node {node}: {len(beats)} heartbeats on vcan0, longest gaps "
                      + ", ".join(f"{g * 1000:.0f} ms after {a:.3f}" for g, a in gaps), flush=True)
        else:
            for line in daemon_log_path.read_text().splitlines():
                if "real-time loop" in line or "fault" in line or "jog" in line or "e-stop" in line:
                    print("nurbsd: " + line, flush=True)

    print(f"{len(failures)} check(s) failed" if failures else "all checks passed", flush=True)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
