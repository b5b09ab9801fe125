#!/usr/bin/env python3
"""In the VM, on vcan0: the operator's verbs on nurbsd (its CANopen master) against nurbs-drive-sim,
with candump recording every frame, driven by nurbsctl and the independent Cyclone DDS client.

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


def read_candump(path):
    """[(kind, node, a, b)] in bus order: ('sync',), ('rpdo', node, controlword, target), ('tpdo', node, statusword, pos)."""
    out = []
    for line in open(path):
        parts = line.split()
        if len(parts) < 3 or "#" not in parts[2]:
            continue
        ident, data = parts[2].split("#", 1)
        ident = int(ident, 16)
        raw = bytes.fromhex(data) if data else b""
        if ident == 0x080:
            out.append(("sync", 0, 0, 0))
        elif 0x200 < ident < 0x280 and len(raw) >= 6:
            out.append(("rpdo", ident - 0x200, int.from_bytes(raw[0:2], "little"), int.from_bytes(raw[2:6], "little", signed=True)))
        elif 0x180 < ident < 0x200 and len(raw) >= 6:
            out.append(("tpdo", ident - 0x180, int.from_bytes(raw[0:2], "little"), int.from_bytes(raw[2:6], "little", signed=True)))
    return out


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
    from nurbsd_dds import Client, use_loopback
    use_loopback()

    work = Path(tempfile.mkdtemp(prefix="nurbsd-operator-", dir="/tmp"))
    programs = work / "programs"
    programs.mkdir()
    (programs / "steps.ngc").write_text("G21 G90 G17 G54 G61\nG1 X10 Y0 Z0 F1200\nG1 X30 Y5\nG1 X30 Y25\nG1 X5 Y25\nM2\n")
    (programs / "long-line.ngc").write_text((HERE / "long-line.ngc").read_text())
    dump_path = work / "bus.log"
    dump = subprocess.Popen(["candump", "-L", "vcan0"], stdout=open(dump_path, "w"), stderr=subprocess.STDOUT)
    sim_log = open(work / "drive-sim.log", "w")
    daemon_log_path = work / "nurbsd.log"
    daemon_log = open(daemon_log_path, "w")
    sim = subprocess.Popen([args.drive_sim, "--bus", "socketcan:vcan0", "--nodes", "1-3"], stdout=sim_log,
                           stderr=subprocess.STDOUT)
    time.sleep(0.5)
    daemon = subprocess.Popen([args.nurbsd, "--machine", str(MACHINE), "--bus", "socketcan:vcan0", "--programs",
                               str(programs), "--domain", str(args.domain)], stdout=daemon_log, stderr=subprocess.STDOUT)
    env = dict(os.environ)

    def ctl(*a):
        r = subprocess.run([args.nurbsctl, "--domain", str(args.domain), "--machine", NAME, "--timeout", "30", *a],
                           capture_output=True, text=True, timeout=120, env=env)
        return r

    def frames_since(mark):
        return read_candump(dump_path)[mark:]

    def mark():
        time.sleep(0.3)
        return len(read_candump(dump_path))

    states = {"idle", "loaded", "running", "paused", "done", "aborted", "fault", "jogging", "mdi"}
    try:
        client = Client(args.domain, name="operator-python-client")
        client.wait_for([NAME], timeout=90)

        def rest():
            deadline = time.monotonic() + 60
            while time.monotonic() < deadline:
                s = client.wait_state(NAME, states, timeout=60)
                if s.state not in ("jogging", "mdi", "running") and s.feed_mm_s == 0.0:
                    return s
                time.sleep(0.05)
            return s

        # 6. Bad arguments first, from rest: refused with the reason, nothing moves.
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
            k = max(i for i in range(len(seq_x)) if seq_x[i] == 30000 and seq_y[i] == 5000)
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
              f"dead-man stop: {measured if measured is None else round(measured, 4)} mm, the ramp's {expected:.4f} mm")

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
        client.request(NAME, "load", "long-line.ngc", timeout=30)
        client.request(NAME, "start", timeout=30)
        client.wait_state(NAME, {"running"}, timeout=30)
        time.sleep(1.0)
        m = mark()
        r = ctl("estop")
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
            (rpdo if f[0] == "rpdo" else tpdo)[f[1]] = f[2]
            if sent is None and len(rpdo) == 3 and all((cw & 0x6) == 0x2 for cw in rpdo.values()):
                sent = syncs
            if sent is not None and stopped is None and len(tpdo) == 3 and all((sw & 0x6F) == 0x07 for sw in tpdo.values()):
                stopped = syncs
        check(sent is not None and stopped is not None and stopped - sent <= 2,
              f"e-stop: every drive in quick stop active {None if stopped is None else stopped - sent} cycle(s) "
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
        for line in daemon_log_path.read_text().splitlines():
            if "real-time loop" in line or "fault" in line or "jog" in line or "e-stop" in line:
                print("nurbsd: " + line, flush=True)

    print(f"{len(failures)} check(s) failed" if failures else "all checks passed", flush=True)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
