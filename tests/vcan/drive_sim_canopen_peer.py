#!/usr/bin/env python3
"""The python `canopen` library (PyPI), an independent CANopen master, against nurbs-drive-sim on a
real SocketCAN interface (vcan0 in the VM):

  1. reads the simulated drive's object dictionary over SDO using the shipped EDS and checks every
     readable entry against the EDS default (the entries the drive itself updates excepted);
  2. checks SDO aborts, the heartbeat producer and the boot-up message;
  3. remaps TPDO1 with canopen's own PDO code (statusword + position + mode display);
  4. takes the drive through the CiA 402 states to Operation enabled with `canopen.BaseNode402`;
  5. moves it in cyclic synchronous position (SYNC + RPDO1 from canopen, TPDO1 back) and checks the
     reported position follows, then checks the recorder's CSV saw the targets;
  6. injects a fault over SDO (0x2002), waits for the EMCY, and resets the fault; then asks for
     more speed than the axis has, and sees the following error fault (EMCY 0x8611); then produces
     the master's heartbeat, configures the drive's consumer (0x1016) and abort connection option
     (0x6007), stops the heartbeat mid-move and sees the drive quick-stop by itself (EMCY 0x8130);
  7. checks the command-line faults of node 2 (heartbeat stops after 50 SYNCs, fault 0x5530
     after 100 SYNCs).

Usage: drive_sim_canopen_peer.py SIMULATOR EDS [--channel vcan0]
Exit status 0 when every check passed; prints one line per check and a closing count.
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
from canopen.sdo.exceptions import SdoAbortedError

# Objects whose value is the drive's live state, not its default.
LIVE = {0x1001, 0x6041, 0x6061, 0x6062, 0x6064, 0x606C, 0x60F4, 0x603F}
# 20 ms cycle: the python master in a TCG-emulated VM keeps it; the drive's 0x60C2 is set to match.
CYCLE_S = 0.02

checks = {"passed": 0, "failed": 0}


def check(ok, what):
    checks["passed" if ok else "failed"] += 1
    print(("ok    " if ok else "FAIL  ") + what, flush=True)
    return ok


class MasterCycle(threading.Thread):
    """The master's cycle: RPDO1, then SYNC, every period, so each target takes effect at the next
    SYNC. Like a real master it computes the target in the cycle (a ramp when asked), so the drive
    sees one step per SYNC however late the emulated VM runs this thread.
    (python-can's periodic tasks need the kernel's CAN_BCM, which the VM does not load.)"""

    def __init__(self, network, rpdo, period):
        super().__init__(daemon=True)
        self.network, self.rpdo, self.period = network, rpdo, period
        self.halt = threading.Event()
        self.ramp_done = threading.Event()
        self.cycles = 0
        self.steps_left = 0
        self.step = 0
        # The master's own heartbeat (node 127, Operational) every `heartbeat_cycles` cycles; 0: none.
        self.heartbeat_cycles = 0
        self.last_heartbeat = None

    def ramp(self, step, cycles):
        """From the next cycle on, add step to the target position in each of the next cycles."""
        self.ramp_done.clear()
        self.step, self.steps_left = step, cycles

    def run(self):
        due = time.monotonic()
        while not self.halt.is_set():
            if self.steps_left > 0:
                self.rpdo["Target position"].raw += self.step
                self.steps_left -= 1
                if self.steps_left == 0:
                    self.ramp_done.set()
            self.rpdo.transmit()
            self.network.sync.transmit()
            if self.heartbeat_cycles and self.cycles % self.heartbeat_cycles == 0:
                self.network.send_message(0x77F, [0x05])
                self.last_heartbeat = time.monotonic()
            self.cycles += 1
            due += self.period
            self.halt.wait(max(0.0, due - time.monotonic()))

    def stop(self):
        self.halt.set()
        self.join()


def read_dictionary(node):
    """Uploads every readable entry the EDS lists; returns (entries read, mismatches, seconds)."""
    read, mismatches = 0, []
    start = time.monotonic()
    for obj in node.object_dictionary.values():
        variables = [obj] if isinstance(obj, canopen.objectdictionary.ODVariable) else list(obj.values())
        for var in variables:
            if "r" not in var.access_type and var.access_type != "const":
                continue
            value = node.sdo.upload(var.index, var.subindex)
            read += 1
            if var.index in LIVE:
                continue
            decoded = var.decode_raw(value)
            if decoded != var.default:
                mismatches.append(f"0x{var.index:04X}:{var.subindex} = {decoded!r}, EDS default {var.default!r}")
    return read, mismatches, time.monotonic() - start


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("simulator")
    parser.add_argument("eds")
    parser.add_argument("--channel", default="vcan0")
    args = parser.parse_args()

    record = os.path.join(tempfile.mkdtemp(prefix="drive-sim-peer-"), "targets.csv")
    network = canopen.Network()
    network.connect(interface="socketcan", channel=args.channel)
    node = canopen.BaseNode402(1, args.eds)
    # The emulated VM on a shared machine answers in milliseconds but stalls for up to ~0.2 s:
    # give canopen's waits room (its defaults are 0.3 s for SDO, 0.4..0.8 s for state changes).
    node.sdo.RESPONSE_TIMEOUT = 2.0
    node.TIMEOUT_SWITCH_STATE_SINGLE = 2.0
    node.TIMEOUT_SWITCH_STATE_FINAL = 5.0
    node.TIMEOUT_SWITCH_OP_MODE = 2.0
    node.TIMEOUT_CHECK_TPDO = 1.0
    node.TIMEOUT_RESET_FAULT = 2.0
    network.add_node(node)
    other = canopen.RemoteNode(2, args.eds)
    other.sdo.RESPONSE_TIMEOUT = 2.0
    network.add_node(other)
    sim = subprocess.Popen([args.simulator, "--bus", f"socketcan:{args.channel}", "--nodes", "1-2",
                            "--record", record, "--stop-heartbeat", "2@50", "--fault", "2:0x5530@100"])
    last_target = None
    cycle = MasterCycle(network, node.rpdo[1], CYCLE_S)
    try:
        last_target = run(network, node, other, cycle)
    finally:
        if cycle.is_alive():
            cycle.stop()
        sim.terminate()
        code = sim.wait(timeout=10)
        check(code == 0, f"simulator exits cleanly on SIGTERM (status {code})")
        network.disconnect()
    if last_target is not None:
        check_record(record, last_target)  # the recorder has flushed once the simulator stopped
    print(f"drive_sim_canopen_peer: {checks['passed']} passed, {checks['failed']} failed")
    return 0 if checks["failed"] == 0 else 1


def run(network, node, other, cycle):
    """The checks on the bus; returns the last target position sent."""
    # Boot-up: the simulator was started after the network, so its boot-up message is seen.
    node.nmt.wait_for_bootup(10)
    check(node.nmt.state == "PRE-OPERATIONAL", "boot-up message, node in PRE-OPERATIONAL")

    # 1. The whole dictionary over SDO, through the shipped EDS.
    count, mismatches, seconds = read_dictionary(node)
    check(not mismatches, f"read {count} entries over SDO in {seconds:.2f} s "
                          f"({1000 * seconds / count:.2f} ms each); all match the EDS defaults"
                          + ("" if not mismatches else ": " + "; ".join(mismatches[:5])))
    check(node.sdo["Manufacturer device name"].raw == "nurbsd drive simulator",
          "segmented upload of 0x1008 Manufacturer device name")
    check(node.sdo["Supported drive modes"].raw & 0x80 == 0x80, "0x6502 advertises CSP")

    # 2. Aborts and heartbeat.
    try:
        node.sdo["Device type"].raw = 1
        check(False, "write to read-only 0x1000 is refused")
    except SdoAbortedError as e:
        check(e.code == 0x06010002, f"write to read-only 0x1000 aborted with 0x{e.code:08X}")
    try:
        node.sdo.upload(0x1234, 0)
        check(False, "unknown object is refused")
    except SdoAbortedError as e:
        check(e.code == 0x06020000, f"upload of unknown 0x1234 aborted with 0x{e.code:08X}")
    node.sdo["Producer heartbeat time"].raw = 100
    node.nmt.wait_for_heartbeat(1.0)
    t0 = time.monotonic()
    for _ in range(5):
        node.nmt.wait_for_heartbeat(1.0)
    period = (time.monotonic() - t0) / 5
    check(0.08 < period < 0.12, f"heartbeat producer at 100 ms (measured {1000 * period:.1f} ms over 5 beats)")

    other.sdo["Producer heartbeat time"].raw = 100
    other.nmt.wait_for_heartbeat(1.0)

    # 3. Remap TPDO1 with canopen's PDO code: statusword, position actual, mode display.
    node.sdo[0x60C2][1].raw = int(CYCLE_S * 1000)
    node.sdo[0x60C2][2].raw = -3
    node.tpdo.read()
    node.rpdo.read()
    tpdo = node.tpdo[1]
    tpdo.clear()
    tpdo.add_variable(0x6041)
    tpdo.add_variable(0x6064)
    tpdo.add_variable(0x6061)
    tpdo.trans_type = 1
    tpdo.enabled = True
    tpdo.save()
    check(node.sdo[0x1A00][0].raw == 3 and node.sdo[0x1A00][3].raw == 0x60610008,
          "TPDO1 remapped over SDO to 0x6041 + 0x6064 + 0x6061")
    # TPDO2, off out of the box: the drive's own following error and velocity.
    tpdo2 = node.tpdo[2]
    tpdo2.clear()
    tpdo2.add_variable(0x60F4)
    tpdo2.add_variable(0x606C)
    tpdo2.trans_type = 1
    tpdo2.enabled = True
    tpdo2.save()
    check(node.sdo[0x1801][1].raw & 0x80000000 == 0, f"TPDO2 created on COB-ID 0x{tpdo2.cob_id:X}")

    # 4. CiA 402 to Operation enabled in CSP with BaseNode402.
    node.setup_402_state_machine(read_pdos=True)
    node.nmt.state = "OPERATIONAL"
    rpdo = node.rpdo[1]
    start_position = node.sdo["Position actual value"].raw
    rpdo["Target position"].raw = start_position
    rpdo["Controlword"].raw = 0x06
    cycle.start()
    node.op_mode = "CYCLIC SYNCHRONOUS POSITION"
    check(node.op_mode == "CYCLIC SYNCHRONOUS POSITION", "mode of operation CSP, read back from TPDO1")
    visited = []
    for state in ("SWITCH ON DISABLED", "READY TO SWITCH ON", "SWITCHED ON", "OPERATION ENABLED"):
        node.state = state
        visited.append(node.state)
    check(visited == ["SWITCH ON DISABLED", "READY TO SWITCH ON", "SWITCHED ON", "OPERATION ENABLED"],
          f"BaseNode402 walked {' -> '.join(visited)}")

    # 5. Move: a ramp of 200 counts per cycle (10000 counts/s) for 100 cycles, then hold.
    worst_following_error = 0
    speeds = []
    target = start_position + 100 * 200
    cycle.ramp(200, 100)
    while not cycle.ramp_done.is_set():
        tpdo2.wait_for_reception(1.0)
        worst_following_error = max(worst_following_error, abs(tpdo2["Following error actual value"].raw))
        speeds.append(tpdo2["Velocity actual value"].raw)
    for _ in range(10):
        tpdo.wait_for_reception(1.0)
    final = node.tpdo_values[0x6064]
    check(abs(final - target) <= 2, f"TPDO position follows: final {final} for target {target}")
    check(worst_following_error <= 5, f"drive's following error 0x60F4 while moving at most "
                                      f"{worst_following_error} counts (TPDO2)")
    cruise = sorted(speeds)[len(speeds) // 2]
    check(abs(cruise - 10000) <= 100, f"drive's velocity 0x606C while moving {cruise} counts/s (median of "
                                      f"{len(speeds)} TPDO2), 10000 asked")
    check(node.state == "OPERATION ENABLED", "still Operation enabled after the move")

    # 6. Fault over SDO: EMCY, Fault state, reset.
    node.emcy.reset()
    node.sdo["Fault injection EMCY code"].raw = 0x4310
    # The drive sends the EMCY as it takes the fault, before it answers the SDO write.
    deadline = time.monotonic() + 2.0
    while not node.emcy.log and time.monotonic() < deadline:
        time.sleep(0.01)
    emcy = node.emcy.log[0] if node.emcy.log else None
    check(emcy is not None and emcy.code == 0x4310 and emcy.register == 0x09,
          f"EMCY 0x4310 with error register 0x09 ({emcy})")
    node.check_statusword()
    node.check_statusword()
    check(node.state == "FAULT", "drive in FAULT after the injected fault")
    node.reset_from_fault()
    check(node.state == "OPERATION ENABLED", "BaseNode402.reset_from_fault back to OPERATION ENABLED")

    # 6b. A path the axis cannot follow: 10000 counts/s asked of 1000, window 100 counts.
    node.sdo["Max profile velocity"].raw = 1000
    node.sdo["Following error window"].raw = 100
    node.emcy.reset()
    cycle.ramp(200, 50)
    target += 50 * 200
    deadline = time.monotonic() + 5.0
    while 0x8611 not in [e.code for e in node.emcy.log] and time.monotonic() < deadline:
        time.sleep(0.01)
    codes = [hex(e.code) for e in node.emcy.log]
    check(codes[:1] == ["0x8611"], f"following error beyond 0x6065 while moving: EMCY {codes}")
    node.check_statusword()
    node.check_statusword()
    check(node.state in ("FAULT REACTION ACTIVE", "FAULT"), f"drive faulted ({node.state})")
    cycle.ramp_done.wait(5.0)
    node.state = "SWITCH ON DISABLED"

    # 6c. The drive guards its master as CiA 301/402 say: python canopen's master produces a heartbeat
    # (node 127, every 100 ms) and sets the drive's consumer 0x1016 and abort connection option 0x6007;
    # when the heartbeat stops (SYNC and RPDOs go on), the drive quick-stops by itself.
    node.sdo["Max profile velocity"].raw = 1_000_000
    node.sdo["Following error window"].raw = 10_000
    consumer_ms = 500  # the emulated VM stalls for up to ~0.2 s
    node.sdo[0x1016][1].raw = (127 << 16) | consumer_ms
    node.sdo["Abort connection option code"].raw = 3  # quick stop
    node.sdo["Quick stop option code"].raw = 2  # quick-stop ramp, then Switch on disabled
    check(node.sdo[0x1016][1].raw == (127 << 16) | consumer_ms, "0x1016:1 consumer heartbeat time written")
    cycle.heartbeat_cycles = int(round(0.1 / CYCLE_S))
    time.sleep(0.5)
    rpdo["Target position"].raw = node.sdo["Position actual value"].raw
    node.state = "OPERATION ENABLED"
    check(node.state == "OPERATION ENABLED", "Operation enabled again, the master's heartbeat running")
    cycle.ramp(200, 400)
    time.sleep(2.0)
    check(node.state == "OPERATION ENABLED", "still Operation enabled after 2 s of heartbeats")
    node.emcy.reset()
    cycle.heartbeat_cycles = 0  # the master's heartbeat stops; its SYNC and RPDOs go on
    last = cycle.last_heartbeat
    deadline = time.monotonic() + 5.0
    while 0x8130 not in [e.code for e in node.emcy.log] and time.monotonic() < deadline:
        time.sleep(0.005)
    seen = time.monotonic()
    codes = [hex(e.code) for e in node.emcy.log]
    check("0x8130" in codes, f"EMCY 0x8130 (heartbeat consumer) after the master's heartbeat stopped: {codes}")
    late_ms = 1000 * (seen - last)
    check(consumer_ms < late_ms < consumer_ms + 300,
          f"the drive noticed {late_ms:.0f} ms after the last heartbeat (consumer time {consumer_ms} ms)")
    statusword = node.sdo["Statusword"].raw
    check(statusword & 0x6F == 0x07 or statusword & 0x4F == 0x40,
          f"the drive left Operation enabled by itself: quick stop active or switch on disabled (0x{statusword:04X})")
    time.sleep(0.3)
    check(node.nmt.state == "PRE-OPERATIONAL", f"0x1029: NMT Pre-operational after the loss ({node.nmt.state})")
    cycle.ramp_done.wait(10.0)

    cycle.stop()
    check(cycle.cycles > 100, f"{cycle.cycles} master cycles (RPDO1 + SYNC) at {1000 * CYCLE_S:.0f} ms")

    # 7. Node 2's faults from the command line, counted in SYNC frames.
    silent = time.time() - other.nmt.timestamp
    check(silent > 1.0, f"node 2 (--stop-heartbeat 2@50): last heartbeat {silent:.1f} s ago")
    codes = [e.code for e in other.emcy.log]
    check(0x5530 in codes, f"node 2 (--fault 2:0x5530@100): EMCY codes {[hex(c) for c in codes]}")
    check(other.sdo["Statusword"].raw & 0x4F == 0x08, "node 2 in Fault, its SDO server still answering")
    return target


def check_record(record, last_target):
    with open(record) as f:
        rows = [r for r in csv.DictReader(f) if r["node"] == "1" and r["event"] == "target"]
    targets = [int(r["target_position"]) for r in rows]
    check(len(rows) > 100 and last_target in targets,
          f"recorder: {len(rows)} target rows for node 1, the last target {last_target} among them")
    syncs = [int(r["sync_count"]) for r in rows]
    check(syncs == sorted(syncs), "recorder: SYNC counts never go back")


if __name__ == "__main__":
    sys.exit(main())
