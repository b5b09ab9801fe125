"""A fleet on one secured domain: N daemons (nurbsd-sim --bus sim, each with its identity) and two
operators (independent Python clients, each in a process of its own, both granted every machine).
Measures, per operator: discovery (participant created -> every machine's status heard and its
command reader matched), command round trip p50/p99 (override 1.0 to the machines in turn), and the
status rate each machine is heard at. Loopback only, a discovery tag of its own.

  build/venv/bin/python tests/bench/fleet_bench.py --nurbsd-sim build/release/tools/nurbsd-sim/nurbsd-sim
"""
import argparse
import json
import os
import random
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(ROOT / "tests" / "integration"))
from nurbsd_dds import machine_file_named  # noqa: E402  (sets the discovery tag too)

LOOPBACK = ('<CycloneDDS><Domain id="any"><General><Interfaces><NetworkInterface name="lo"/></Interfaces>'
            '<AllowMulticast>false</AllowMulticast></General><Discovery><ParticipantIndex>auto</ParticipantIndex>'
            '<MaxAutoParticipantIndex>60</MaxAutoParticipantIndex><Peers><Peer address="127.0.0.1"/></Peers>'
            f'<Tag>nurbsd-test-fleet-{os.getpid()}</Tag></Discovery></Domain></CycloneDDS>')


def operator(args):
    from nurbsd_dds import Client, publication_matched
    from security_probe import security_qos
    machines = [f"m{i:02d}" for i in range(1, args.machines + 1)]
    started = time.monotonic()
    client = Client(args.domain, name=Path(args.identity).name, machines=tuple(machines),
                    qos=security_qos(args.identity))
    writers = {m: client.writer(m) for m in machines}
    while time.monotonic() - started < 120:
        client.poll()
        if all(m in client.latest for m in machines) and all(publication_matched(w) > 0 for w in writers.values()):
            break
        time.sleep(0.01)
    discovery = time.monotonic() - started
    heard = sum(1 for m in machines if m in client.latest)
    trips = []
    for i in range(args.round_trips):
        m = machines[i % len(machines)]
        sent = time.monotonic()
        command_id = client.send(m, "override", "1.0")
        while time.monotonic() - sent < 5:
            client.poll()
            if client.replies_to(command_id):
                trips.append(1000 * (time.monotonic() - sent))
                break
        client.reply_log.clear()
    client.poll()
    client.status_log.clear()
    window_start = time.monotonic()
    while time.monotonic() - window_start < args.status_window:
        client.poll()
        time.sleep(0.01)
    window = time.monotonic() - window_start
    per_machine = [sum(1 for (m, _, _) in client.status_log if m == name) / window for name in machines]
    trips.sort()
    print(json.dumps({
        "operator": Path(args.identity).name, "machines_heard": heard, "discovery_s": round(discovery, 3),
        "round_trips": len(trips),
        "p50_ms": round(statistics.median(trips), 2) if trips else None,
        "p99_ms": round(trips[min(len(trips) - 1, int(0.99 * len(trips)))], 2) if trips else None,
        "status_hz_min": round(min(per_machine), 1), "status_hz_mean": round(statistics.mean(per_machine), 1)}))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--nurbsd-sim")
    ap.add_argument("--machines", type=int, default=16)
    ap.add_argument("--domain", type=int, default=150)
    ap.add_argument("--round-trips", type=int, default=320)
    ap.add_argument("--status-window", type=float, default=5.0)
    ap.add_argument("--operator-identity", dest="identity", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.identity:
        return operator(args)
    os.environ["CYCLONEDDS_URI"] = LOOPBACK
    os.environ.pop("NURBSD_INSECURE", None)
    root = Path(tempfile.mkdtemp(prefix="nurbsd-fleet-"))
    machines = [f"m{i:02d}" for i in range(1, args.machines + 1)]
    everything = ",".join(machines)
    subprocess.run([ROOT / "tools" / "nurbsd-cell", root / "cell", "--domain", str(args.domain),
                    *[f"daemon:{m}" for m in machines], f"operator:op1={everything}", f"operator:op2={everything}"],
                   check=True, capture_output=True)
    programs = root / "programs"
    programs.mkdir()

    daemons = []
    try:
        for m in machines:
            machine_file = root / f"{m}.toml"
            machine_file.write_text(machine_file_named(m))
            log = open(root / f"{m}.log", "wb")
            daemons.append(subprocess.Popen(
                [args.nurbsd_sim, "--machine", machine_file, "--programs", programs, "--bus", "sim",
                 "--domain", str(args.domain), "--identity", root / "cell" / f"nurbsd-{m}"],
                stdout=log, stderr=subprocess.STDOUT))
        started = time.monotonic()
        operators = [subprocess.Popen([sys.executable, __file__, "--machines", str(args.machines), "--domain",
                                       str(args.domain), "--round-trips", str(args.round_trips), "--status-window",
                                       str(args.status_window), "--operator-identity", str(root / "cell" / op)],
                                      stdout=subprocess.PIPE, text=True) for op in ("op1", "op2")]
        results = [json.loads(p.communicate(timeout=600)[0].strip().splitlines()[-1]) for p in operators]
        print(f"fleet of {args.machines} daemons (nurbsd-sim --bus sim) and 2 operators on one secured domain, "
              f"operators started with the daemons; whole run {time.monotonic() - started:.1f} s")
        print("| operator | machines heard | discovery s | round trips | p50 ms | p99 ms | status Hz per machine (min / mean) |")
        print("|---|---|---|---|---|---|---|")
        for r in results:
            print(f"| {r['operator']} | {r['machines_heard']} | {r['discovery_s']} | {r['round_trips']} | {r['p50_ms']} "
                  f"| {r['p99_ms']} | {r['status_hz_min']} / {r['status_hz_mean']} |")
    finally:
        for d in daemons:
            d.terminate()
        for d in daemons:
            try:
                d.wait(30)
            except subprocess.TimeoutExpired:
                d.kill()
        shutil.rmtree(root, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
