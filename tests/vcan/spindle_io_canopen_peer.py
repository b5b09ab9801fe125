#!/usr/bin/env python3
"""The python `canopen` library (PyPI), an independent CANopen master, against nurbs-drive-sim's
spindle and digital I/O node on a real SocketCAN interface (vcan0 in the VM):

  1. the drive (node 5) through the shipped EDS: profile velocity mode (0x6060 = 3) written and read
     back in its display (0x6061), 0x6502 says it supports it;
  2. Operation enabled by controlword over SDO, a target velocity (0x60FF) over SDO, SYNCs from the
     master: the velocity actual (0x606C) ramps at the profile acceleration (0x6083) to the target and
     statusword bit 10 (target reached) is set; a new target of 0 ramps it down on the deceleration;
  3. the I/O node (node 6) through its shipped EDS: device type CiA 401 with outputs, outputs written
     over SDO (0x6200:01) and read back, then written in its RPDO1 and read back over SDO; the inputs
     (0x6000:01) read 0; the record of its outputs lists both changes.

Usage: spindle_io_canopen_peer.py SIMULATOR DRIVE_EDS IO_EDS [--channel vcan0]
"""
import argparse
import csv
import os
import subprocess
import sys
import tempfile
import threading
import time

import canopen

CYCLE_S = 0.02
checks = {"passed": 0, "failed": 0}


def check(ok, what):
    checks["passed" if ok else "failed"] += 1
    print(("ok    " if ok else "FAIL  ") + what, flush=True)
    return ok


class Syncs(threading.Thread):
    """SYNC every cycle: the simulated drive runs one interpolation period per SYNC."""

    def __init__(self, network):
        super().__init__(daemon=True)
        self.network = network
        self.halt = threading.Event()

    def run(self):
        due = time.monotonic()
        while not self.halt.is_set():
            self.network.sync.transmit()
            due += CYCLE_S
            self.halt.wait(max(0.0, due - time.monotonic()))


def wait_for(predicate, timeout):
    until = time.monotonic() + timeout
    while time.monotonic() < until:
        value = predicate()
        if value:
            return value
        time.sleep(0.05)
    return predicate()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("simulator")
    ap.add_argument("drive_eds")
    ap.add_argument("io_eds")
    ap.add_argument("--channel", default="vcan0")
    args = ap.parse_args()

    work = tempfile.mkdtemp(prefix="spindle-io-", dir="/tmp")
    record = os.path.join(work, "record.csv")
    sim = subprocess.Popen([args.simulator, "--bus", f"socketcan:{args.channel}", "--nodes", "5", "--io-nodes", "6",
                            "--record", record], stdout=sys.stdout, stderr=sys.stderr)
    network = canopen.Network()
    network.connect(interface="socketcan", channel=args.channel)
    syncs = Syncs(network)
    try:
        time.sleep(1.0)
        spindle = network.add_node(5, args.drive_eds)
        io = network.add_node(6, args.io_eds)
        for node in (spindle, io):
            node.sdo.RESPONSE_TIMEOUT = 5.0

        # 1. Profile velocity mode.
        modes = spindle.sdo[0x6502].raw
        check(modes & (1 << 2) != 0, f"0x6502 = 0x{modes:08X} has profile velocity (bit 2)")
        spindle.sdo[0x6060].raw = 3
        check(spindle.sdo[0x6061].raw == 3, "0x6060 = 3 is read back in 0x6061 (profile velocity)")
        accel = 6000  # counts/s^2: 1 count per rpm, so 6000 rpm/s
        spindle.sdo[0x6083].raw = accel
        spindle.sdo[0x6084].raw = 2 * accel
        spindle.sdo[0x60C2][1].raw = int(CYCLE_S * 1000)
        spindle.sdo[0x60C2][2].raw = -3

        # 2. Enabled, a target, SYNCs: the velocity ramps there.
        network.nmt.state = "OPERATIONAL"
        time.sleep(0.2)
        for cw in (0x06, 0x07, 0x0F):
            spindle.sdo[0x6040].raw = cw
            time.sleep(0.05)
        status = spindle.sdo[0x6041].raw
        check(status & 0x6F == 0x27, f"statusword 0x{status:04X}: Operation enabled")
        syncs.start()
        target = 3000
        spindle.sdo[0x60FF].raw = target
        t0 = time.monotonic()
        reached = wait_for(lambda: spindle.sdo[0x6041].raw & 0x0400 and spindle.sdo[0x606C].raw == target, 30)
        t1 = time.monotonic()
        velocity = spindle.sdo[0x606C].raw
        check(reached, f"velocity actual 0x606C = {velocity} reaches the target {target}, statusword bit 10 set")
        # 3000 counts/s at 6000 counts/s^2 take 0.5 s of SYNCs; the VM may run late, never early.
        check(t1 - t0 >= 0.4, f"the ramp took {t1 - t0:.2f} s of SYNCs (>= 0.5 s at the profile acceleration)")
        spindle.sdo[0x60FF].raw = 0
        check(wait_for(lambda: spindle.sdo[0x606C].raw == 0, 30), "a target of 0 brings it to a standstill")

        # 3. The I/O node.
        device = io.sdo[0x1000].raw
        check(device & 0xFFFF == 401 and device & 0x20000, f"I/O node device type 0x{device:08X}: CiA 401 with outputs")
        io.sdo[0x6200][1].raw = 0x05
        check(io.sdo[0x6200][1].raw == 0x05, "outputs 0x05 written over SDO read back")
        network.send_message(0x200 + 6, bytes([0x02]))
        check(wait_for(lambda: io.sdo[0x6200][1].raw == 0x02, 10), "outputs 0x02 sent in RPDO1 read back over SDO")
        check(io.sdo[0x6000][1].raw == 0, "inputs read 0 (nothing wired)")
    finally:
        syncs.halt.set()
        network.disconnect()
        sim.terminate()
        sim.wait(30)
    with open(record) as f:
        rows = list(csv.DictReader(f))
    # nurbs-drive-sim --record: one row per event; an I/O node's output change is `outputs`, its value the detail.
    outputs = [int(r["detail"]) for r in rows if r["event"] == "outputs" and r["node"] == "6"]
    check(outputs == [5, 2], f"the recorded output changes are {outputs}")
    print(f"{checks['passed']} passed, {checks['failed']} failed", flush=True)
    return 1 if checks["failed"] else 0


if __name__ == "__main__":
    sys.exit(main())
