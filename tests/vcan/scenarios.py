#!/usr/bin/env python3
"""Several VM scenarios in one VM boot: each scenario script runs as its own process (its own DDS domain and
scratch folder), one after the other, its output prefixed with nothing but framed by a banner; each reports
its own pass or fail and time, and a summary at the end names the failed ones. Exit status 1 if any failed.

A boot and a Python start under TCG cost tens of seconds on a loaded host: CTest registers the daemon
scenarios as one test of this runner (tests/vcan/daemon.cmake). One scenario alone, in a VM:
  tools/vcan-vm -- build/venv/bin/python tests/vcan/scenarios.py --only operator ARGS...

Usage: scenarios.py --nurbsd B --nurbsctl B --drive-sim B --client-dir DIR [--only NAME]...
"""
import argparse
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent


def scenarios(args):
    """(name, command, timeout s), in the order they run. Each gets a DDS domain of its own, so that
    a process one left behind cannot answer for the next one's daemon. The timeouts are for a loaded
    2-core host (operator: 400 s seen there), several times what an idle one takes."""
    py = sys.executable
    client = ["--client-dir", args.client_dir]
    return [
        ("machine_codes", [py, HERE / "daemon" / "mcodes_end_to_end.py", "--nurbsd", args.nurbsd,
                           "--drive-sim", args.drive_sim, *client, "--domain", "92"], 600),
        ("operator", [py, HERE / "daemon" / "operator.py", "--nurbsd", args.nurbsd, "--nurbsctl", args.nurbsctl,
                      "--drive-sim", args.drive_sim, *client, "--domain", "93"], 900),
        ("failsafe", [py, HERE / "failsafe" / "failsafe.py", "--nurbsd", args.nurbsd, "--drive-sim", args.drive_sim,
                      *client, "--domain", "94"], 900),
    ]


def main():
    ap = argparse.ArgumentParser()
    for option in ("--nurbsd", "--nurbsctl", "--drive-sim", "--client-dir"):
        ap.add_argument(option, required=True)
    ap.add_argument("--only", action="append", default=[], help="run this scenario (repeatable); default: all")
    args = ap.parse_args()
    chosen = [s for s in scenarios(args) if not args.only or s[0] in args.only]
    unknown = set(args.only) - {s[0] for s in scenarios(args)}
    if unknown:
        print(f"scenarios.py: no scenario {sorted(unknown)}; there are {[s[0] for s in scenarios(args)]}", flush=True)
        return 2

    results = []
    for name, command, timeout in chosen:
        print(f"\n==== scenario {name}: starting", flush=True)
        started = time.monotonic()
        # A session of its own: a scenario killed on its timeout takes its daemon, simulator and candump
        # with it, which would otherwise answer on vcan0 and DDS in the next one.
        process = subprocess.Popen([str(c) for c in command], start_new_session=True)
        try:
            code = process.wait(timeout)
            outcome = "passed" if code == 0 else f"FAILED (exit status {code})"
        except subprocess.TimeoutExpired:
            # SIGINT first: the script's finally stops its daemon and simulator and prints their logs.
            os.kill(process.pid, signal.SIGINT)
            try:
                process.wait(60)
            except subprocess.TimeoutExpired:
                os.killpg(process.pid, signal.SIGKILL)
                process.wait()
            outcome = f"FAILED (stopped after {timeout} s)"
        try:
            os.killpg(process.pid, signal.SIGKILL)  # whatever it left running
        except ProcessLookupError:
            pass
        seconds = time.monotonic() - started
        results.append((name, outcome, seconds))
        print(f"==== scenario {name}: {outcome} in {seconds:.0f} s", flush=True)

    print("\n==== scenarios:", flush=True)
    for name, outcome, seconds in results:
        print(f"  {name:<15} {outcome} in {seconds:.0f} s", flush=True)
    failed = [name for name, outcome, _ in results if outcome != "passed"]
    print(f"==== {len(failed)} of {len(results)} scenario(s) failed: {', '.join(failed)}" if failed
          else f"==== all {len(results)} scenario(s) passed", flush=True)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
