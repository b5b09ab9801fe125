"""The web pendant's status latency: from a status sample published on DDS to its event read from the
pendant's event stream (GET /api/events, server-sent events), as a browser's EventSource reads it.
web_status_source stamps each sample with its publish time (CLOCK_MONOTONIC); this process reads the
same clock when the event arrives. Prints one JSON line: median, p90, max and the sample count.

Usage: web_status_latency.py --web build/release/tools/nurbsd-web/nurbsd-web \
           --source build/release/tests/bench/web_status_source --machine-file machines/gantry-xyz.toml
"""
import argparse
import http.client
import json
import os
import socket
import statistics
import subprocess
import sys
import tempfile
import time

MACHINE = "bench-web"
DOMAIN = 91


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def connect(port, deadline):
    while True:
        try:
            conn = http.client.HTTPConnection("127.0.0.1", port, timeout=10)
            conn.request("GET", "/api/events", headers={"Host": f"127.0.0.1:{port}", "Accept": "text/event-stream"})
            response = conn.getresponse()
            if response.status == 200:
                return response
            raise RuntimeError(f"GET /api/events: {response.status}")
        except ConnectionRefusedError:
            if time.monotonic() > deadline:
                raise
            time.sleep(0.1)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--web", required=True)
    parser.add_argument("--source", required=True)
    parser.add_argument("--machine-file", required=True)
    parser.add_argument("--samples", type=int, default=150)
    parser.add_argument("--interval-ms", type=int, default=20)
    args = parser.parse_args()
    # Other runs on this host may use the same domain: a discovery tag of this run keeps them apart.
    env = dict(os.environ, CYCLONEDDS_URI=f"<Discovery><Tag>nurbsd-bench-{os.getpid()}</Tag></Discovery>")
    port = free_port()
    with tempfile.TemporaryDirectory() as programs:
        # --insecure: a loopback pendant on a domain of this run only, measuring the relay, not security.
        web = subprocess.Popen([args.web, "--insecure", "--domain", str(DOMAIN), "--port", str(port),
                                "--programs", programs, "--machine-file", args.machine_file],
                               env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        source = None
        try:
            events = connect(port, time.monotonic() + 60)
            source = subprocess.Popen([args.source, str(DOMAIN), MACHINE, str(args.samples), str(args.interval_ms)],
                                      env=env)
            latencies, seen, deadline = [], set(), time.monotonic() + 60 + args.samples * args.interval_ms / 1e3
            while time.monotonic() < deadline:
                line = events.fp.readline()
                if not line:
                    break
                arrived = time.monotonic_ns()
                if not line.startswith(b"data:"):
                    continue
                event = json.loads(line[5:])
                if event.get("machine") != MACHINE or not event.get("present") or event["line"] in seen:
                    continue
                seen.add(event["line"])
                latencies.append((arrived - event["cycles"]) / 1e3)
                if event["line"] == args.samples - 1:
                    break
        finally:
            if source is not None:
                source.wait(timeout=60)
            web.terminate()
            web.wait(timeout=30)
    # The first samples arrive while discovery completes (the transient-local latest): not latency.
    steady = latencies[5:]
    if len(steady) < args.samples // 2:
        sys.exit(f"web_status_latency: {len(latencies)} of {args.samples} statuses arrived")
    steady.sort()
    print(json.dumps({"samples": len(steady), "lost": args.samples - len(latencies),
                      "median_us": statistics.median(steady), "p90_us": steady[int(0.9 * (len(steady) - 1))],
                      "max_us": steady[-1]}))


if __name__ == "__main__":
    main()
