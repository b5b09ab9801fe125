#!/usr/bin/env python3
"""nurbsd's CANopen master against CiA 402 drives made with python canopen's LocalNode, on vcan0.

The drives are an independent slave implementation: python canopen's SDO server and object
dictionary, with the PDOs coded from the mapping the master wrote into that dictionary. candump
records the bus; the record is then checked against CiA 301 / CiA 402 as written out below:
NMT reset -> boot-up -> SDO configuration -> NMT start, SYNC at the cycle rate, one RPDO per drive
per cycle with the ramp's target positions, heartbeats present. Then two injected faults, each
ending in a quick stop of the other drive within its deadline: an EMCY, and a drive whose heartbeat
stops. Exit status 0 when all hold.
Run inside tools/vcan-vm (needs a real vcan0).
"""
import argparse
import struct
import subprocess
import sys
import time
import tomllib

import can
import canopen
from canopen.objectdictionary import ODRecord, ODVariable, ObjectDictionary
from canopen.objectdictionary import datatypes as dt

from candump_record import CandumpRecord

NODES = {1: 0, 2: 1234}  # node -> position actual at power-on (counts); the machine file's drives
RAMP_MM = 10.0
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


# --- the slave: an object dictionary for a CSP drive, served by python canopen ---------------------

def var(index, sub, name, data_type, default, access="rw"):
    v = ODVariable(name, index, sub)
    v.data_type, v.access_type, v.default = data_type, access, default
    return v


def record(index, name, members):
    r = ODRecord(name, index)
    for sub, (mname, data_type, default, access) in enumerate(members):
        r.add_member(var(index, sub, mname, data_type, default, access))
    return r


def drive_dictionary(node):
    od = ObjectDictionary()
    od.add_object(var(0x1000, 0, "Device type", dt.UNSIGNED32, 0x00020192, "ro"))
    od.add_object(var(0x1006, 0, "Communication cycle period", dt.UNSIGNED32, 0))
    od.add_object(var(0x1008, 0, "Manufacturer device name", dt.VISIBLE_STRING, "python canopen LocalNode", "const"))
    od.add_object(record(0x1016, "Consumer heartbeat time", [
        ("Highest sub-index", dt.UNSIGNED8, 1, "const"),
        ("Consumer heartbeat time", dt.UNSIGNED32, 0, "rw")]))
    od.add_object(var(0x1017, 0, "Producer heartbeat time", dt.UNSIGNED16, 0))
    for i in range(4):
        rx = 0x200 + 0x100 * i + node
        tx = 0x180 + 0x100 * i + node
        for base, cob in ((0x1400, rx), (0x1800, tx)):
            default_cob = cob if i == 0 else 0x80000000 | cob
            od.add_object(record(base + i, "PDO communication", [
                ("Highest sub-index", dt.UNSIGNED8, 2, "const"),
                ("COB-ID", dt.UNSIGNED32, default_cob, "rw"),
                ("Transmission type", dt.UNSIGNED8, 0xFF, "rw")]))
        for base in (0x1600, 0x1A00):
            od.add_object(record(base + i, "PDO mapping",
                                 [("Number of entries", dt.UNSIGNED8, 0, "rw")] +
                                 [("Entry", dt.UNSIGNED32, 0, "rw")] * 8))
    od.add_object(var(0x6040, 0, "Controlword", dt.UNSIGNED16, 0))
    od.add_object(var(0x6041, 0, "Statusword", dt.UNSIGNED16, 0x0250, "ro"))
    od.add_object(var(0x6007, 0, "Abort connection option code", dt.INTEGER16, 1))
    od.add_object(var(0x605A, 0, "Quick stop option code", dt.INTEGER16, 2))
    od.add_object(var(0x605E, 0, "Fault reaction option code", dt.INTEGER16, 2))
    od.add_object(var(0x6060, 0, "Modes of operation", dt.INTEGER8, 0))
    od.add_object(var(0x6061, 0, "Modes of operation display", dt.INTEGER8, 0, "ro"))
    od.add_object(var(0x6064, 0, "Position actual value", dt.INTEGER32, NODES[node], "ro"))
    od.add_object(var(0x6065, 0, "Following error window", dt.UNSIGNED32, 0))
    od.add_object(var(0x607A, 0, "Target position", dt.INTEGER32, 0))
    od.add_object(var(0x607F, 0, "Max profile velocity", dt.UNSIGNED32, 1_000_000))
    od.add_object(record(0x60C2, "Interpolation time period", [
        ("Highest sub-index", dt.UNSIGNED8, 2, "const"),
        ("Interpolation time period value", dt.UNSIGNED8, 1, "rw"),
        ("Interpolation time index", dt.INTEGER8, -3, "rw")]))
    od.add_object(var(0x6502, 0, "Supported drive modes", dt.UNSIGNED32, 0x00000081, "ro"))
    return od


class LocalDrive:
    """A LocalNode plus what python canopen's slave side leaves out: boot-up after an NMT reset,
    synchronous PDOs coded from its own mapping objects, and the CiA 402 device control."""

    def __init__(self, network, node):
        self.id = node
        self.node = canopen.LocalNode(node, drive_dictionary(node))
        network.add_node(self.node)
        self.network = network
        self.pending = {}
        self.last_cw = 0
        self.errors = []
        self.applied = []  # (controlword, target) latched on each SYNC while operational
        self.emcy_after = None       # fault injection: EMCY + Fault after this many enabled SYNCs
        self.silent_after = None     # fault injection: stop the heartbeat after this many enabled SYNCs
        self.enabled_syncs = 0
        network.subscribe(0x000, self.on_nmt)
        network.subscribe(0x080, self.on_sync)
        network.subscribe(0x200 + node, self.on_rpdo)
        self.boot()

    def raw(self, index, sub=0):
        # The dictionary's own bytes (what SDO wrote), decoded by the object's type: cheap enough to
        # run on every SYNC in the emulated VM.
        obj = self.node.object_dictionary[index]
        obj = obj[sub] if isinstance(obj, ODRecord) else obj
        return obj.decode_raw(self.node.get_data(index, sub))

    def stored(self, index, sub):
        """The object's bytes as an unsigned number, the way the SDO carried them."""
        return int.from_bytes(self.node.get_data(index, sub), "little")

    def boot(self):
        # CiA 301: initialisation ends with the boot-up message and Pre-operational.
        self.node.nmt.send_command(0x81)
        self.node.nmt.state = "PRE-OPERATIONAL"

    def on_nmt(self, can_id, data, timestamp):
        cmd, target = data[0], data[1]
        if target not in (0, self.id) or cmd not in (0x81, 0x82):
            return
        for index in list(self.node.data_store):  # reset: back to the defaults
            if cmd == 0x81 or 0x1000 <= index <= 0x1FFF:
                del self.node.data_store[index]
        # As if power-cycled between the test's runs: the drive comes back without its fault.
        self.node.set_data(0x6041, 0, struct.pack("<H", 0x0250))
        self.enabled_syncs = 0
        self.applied = []
        self.node.nmt.stop_heartbeat()
        self.boot()

    def mapping(self, map_index):
        entries = []
        for sub in range(1, self.raw(map_index, 0) + 1):
            e = self.raw(map_index, sub)
            entries.append((e >> 16, (e >> 8) & 0xFF, e & 0xFF))
        return entries

    def on_rpdo(self, can_id, data, timestamp):
        cob = self.raw(0x1400, 1)
        if cob & 0x80000000 or (cob & 0x7FF) != can_id:
            self.errors.append(f"RPDO 0x{can_id:03X} while 0x1400:01 = 0x{cob:08X}")
            return
        offset = 0
        for index, sub, bits in self.mapping(0x1600):
            self.pending[(index, sub)] = bytes(data[offset:offset + bits // 8])
            offset += bits // 8
        if offset != len(data):
            self.errors.append(f"RPDO of {len(data)} bytes for a {offset}-byte mapping")

    def on_sync(self, can_id, data, timestamp):
        if self.node.nmt.state != "OPERATIONAL":
            return
        if self.raw(0x1400, 2) == 1:  # synchronous RPDO: latched on SYNC
            for (index, sub), value in self.pending.items():
                self.node.set_data(index, sub, value)
            self.pending = {}
        cw = self.raw(0x6040)
        self.device_control(cw)
        if self.raw(0x6041) & 0x6F == 0x27:
            self.enabled_syncs += 1
            if self.enabled_syncs == self.emcy_after:
                self.node.set_data(0x6041, 0, struct.pack("<H", 0x0218))  # Fault
                self.node.emcy.send(0x2310, 0x03)  # continuous over current; current + generic bits
            if self.enabled_syncs == self.silent_after:
                self.node.nmt.stop_heartbeat()
        if self.raw(0x6041) & 0x6F == 0x27:
            self.node.set_data(0x6064, 0, struct.pack("<i", self.raw(0x607A)))
            self.applied.append((cw, self.raw(0x607A)))
        cob = self.raw(0x1800, 1)
        if not cob & 0x80000000 and self.raw(0x1800, 2) == 1:
            payload = b"".join(self.node.get_data(index, sub)[: bits // 8] for index, sub, bits in self.mapping(0x1A00))
            self.network.send_message(cob & 0x7FF, payload)

    def device_control(self, cw):
        # CiA 402 transitions 2, 3, 4 (and 7/9/12 on disable voltage), states as statusword values.
        sw = self.raw(0x6041)
        if sw & 0x4F == 0x08:
            return  # Fault: stays until a fault reset (not exercised here)
        if not cw & 0x02:
            sw = 0x0250
        elif cw & 0x87 == 0x06 and sw == 0x0250:
            sw = 0x0231
        elif cw & 0x8F == 0x07 and sw == 0x0231:
            sw = 0x0233
        elif cw & 0x8F == 0x0F and sw in (0x0231, 0x0233):
            sw = 0x0233 if sw == 0x0231 else 0x0237
        self.node.set_data(0x6041, 0, struct.pack("<H", sw))
        self.node.set_data(0x6061, 0, struct.pack("<b", self.raw(0x6060)))
        self.last_cw = cw


# --- the record ---------------------------------------------------------------------------------

def expected_configuration(node, cycle_us, heartbeat_ms, window, master_consumer):
    """CiA 301 PDO mapping procedure and the CiA 402 CSP objects, as (index, sub) -> final value."""
    assert cycle_us % 1000 == 0, "the test expects a period in whole ms"
    return {
        (0x1400, 1): 0x200 + node, (0x1400, 2): 1,
        (0x1600, 0): 2, (0x1600, 1): 0x60400010, (0x1600, 2): 0x607A0020,
        (0x1800, 1): 0x180 + node, (0x1800, 2): 1,
        (0x1A00, 0): 2, (0x1A00, 1): 0x60410010, (0x1A00, 2): 0x60640020,
        (0x1401, 1): 0x80000300 + node, (0x1402, 1): 0x80000400 + node, (0x1403, 1): 0x80000500 + node,
        (0x1801, 1): 0x80000280 + node, (0x1802, 1): 0x80000380 + node, (0x1803, 1): 0x80000480 + node,
        (0x1006, 0): cycle_us, (0x1017, 0): heartbeat_ms, (0x6060, 0): 8,
        (0x60C2, 1): cycle_us // 1000, (0x60C2, 2): 0xFD, (0x6065, 0): window,
        # What the drive does alone without its master: consume node 127's heartbeat, quick-stop.
        (0x1016, 1): master_consumer, (0x6007, 0): 3, (0x605A, 0): 2, (0x605E, 0): 2,
    }


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--master", required=True)
    ap.add_argument("--machine", required=True)
    ap.add_argument("--cycles", type=int, default=1000)
    ap.add_argument("--log", help="keep candump's record here too")
    args = ap.parse_args()
    with open(args.machine, "rb") as f:
        machine = tomllib.load(f)
    heartbeat_ms = machine["bus"]["heartbeat_ms"]
    assert {d["node"] for d in machine["drives"]} == set(NODES)

    dump = CandumpRecord("/tmp/canopen_localnode.candump")
    network = canopen.Network()
    network.connect(interface="socketcan", channel="vcan0")
    # Heartbeats are periodic sends; python-can's socketcan bus hands those to the kernel's CAN_BCM,
    # which the VM does not load (can, can-raw, can-dev, vcan): use python-can's thread-based sender.
    network.bus._send_periodic_internal = can.BusABC._send_periodic_internal.__get__(network.bus)
    drives = [LocalDrive(network, n) for n in NODES]
    time.sleep(0.3)
    ramp_cycles = args.cycles // 2

    def run_master(cycles):
        began = time.time()
        done = subprocess.run([args.master, "--bus", "socketcan:vcan0", "--machine", args.machine,
                               "--cycles", str(cycles), "--ramp", str(RAMP_MM), "--ramp-cycles", str(ramp_cycles)],
                              capture_output=True, text=True, timeout=300)
        time.sleep(0.3)
        print(done.stdout + done.stderr)
        return done, began, time.time()

    master, ramp_began, ramp_ended = run_master(args.cycles)
    for d in drives:
        d.ramp_applied = list(d.applied)  # the next run's reset clears `applied`
    drives[1].emcy_after = 50
    emcy_run = run_master(400)
    drives[1].emcy_after = None
    drives[0].silent_after = 50
    silent_run = run_master(1000)  # enable + 50 cycles + a 3 s consumer time, even with skipped cycles
    everything = dump.stop(keep=args.log)
    network.disconnect()
    check_ramp([f for f in everything if ramp_began <= f[0] <= ramp_ended], master, drives, machine, args.cycles, ramp_cycles)
    check_emcy_stop(everything, *emcy_run)
    check_heartbeat_stop(everything, *silent_run, heartbeat_ms)
    print("FAILED: " + "; ".join(failures) if failures else "all checks passed")
    return 1 if failures else 0


def quick_stops_after(frames, t, node):
    """Times of SYNCs after `t`, and the index (in SYNCs) of the first RPDO to `node` with quick stop."""
    syncs = 0
    for ft, ident, d in frames:
        if ft <= t:
            continue
        if ident == 0x080:
            syncs += 1
        elif ident == 0x200 + node and struct.unpack("<Hi", d)[0] == 0x0002:
            return syncs, ft
    return None, None


def check_emcy_stop(everything, master, began, ended):
    frames = [f for f in everything if began <= f[0] <= ended]
    check(master.returncode == 1 and "fault: node 2: emergency: EMCY 0x2310 Continuous over current" in master.stdout,
          "EMCY from node 2 reported by the master, code decoded")
    emcy = next((f for f in frames if f[1] == 0x082), None)
    check(emcy is not None and emcy[2][:3] == b"\x10\x23\x03", "the drive's EMCY frame is 082#102303...")
    if emcy:
        syncs, t = quick_stops_after(frames, emcy[0], 1)
        # Read in the cycle after it arrives, quick stop in that cycle's RPDOs: within two SYNCs.
        check(syncs is not None and syncs <= 2, f"quick stop to node 1 within 2 cycles of the EMCY ({syncs})")


def check_heartbeat_stop(everything, master, began, ended, heartbeat_ms):
    frames = [f for f in everything if began <= f[0] <= ended]
    check(master.returncode == 1 and "fault: node 1: heartbeat lost" in master.stdout,
          "node 1's silence reported by the master as heartbeat lost")
    beats = [f[0] for f in frames if f[1] == 0x701 and f[2] == b"\x05"]
    if beats:
        syncs, t = quick_stops_after(frames, beats[-1], 2)
        consumer = 1.5 * heartbeat_ms / 1000
        late = None if t is None else t - beats[-1]
        # Not before the consumer time; after it by at most the longest gap between two cycles (the
        # master looks once per cycle, and the emulated VM stalls now and then).
        sync_times = [f[0] for f in frames if f[1] == 0x080]
        longest = max((b - a for a, b in zip(sync_times, sync_times[1:])), default=0)
        check(late is not None and consumer - 0.05 <= late <= consumer + 2 * longest + 0.05,
              f"quick stop to node 2 one consumer time ({consumer} s) after node 1's last heartbeat "
              f"({late:.3f} s; longest cycle gap {longest * 1e3:.0f} ms)" if late is not None else "no quick stop")


def check_ramp(frames, master, drives, machine, cycles, ramp_cycles):
    cycle_s = 1.0 / machine["cycle"]["hz"]
    heartbeat_ms = machine["bus"]["heartbeat_ms"]
    drives_by_node = {d["node"]: d for d in machine["drives"]}
    check(master.returncode == 0, "master ran the ramp without a fault")
    # NMT: reset communication of all nodes, boot-ups, configuration, start of all nodes.
    nmt = [(i, d) for i, (t, ident, d) in enumerate(frames) if ident == 0x000]
    check(nmt and nmt[0][1] == b"\x82\x00", "first NMT command is reset communication, all nodes (000#8200)")
    starts = [i for i, d in nmt if d == b"\x01\x00"]
    check(len(starts) == 1, "one NMT start, all nodes (000#0100)")
    start_at = starts[0] if starts else len(frames)
    for n in NODES:
        boot = [i for i, (t, ident, d) in enumerate(frames) if ident == 0x700 + n and d == b"\x00"]
        check(bool(boot) and nmt[0][0] < boot[-1] < start_at, f"node {n} boot-up (0x{0x700 + n:03X}#00) before start")

    # SDO: every request 8 bytes, answered once, no abort; expedited downloads give the configuration.
    for n, drive in zip(NODES, drives):
        requests = [d for t, ident, d in frames if ident == 0x600 + n]
        answers = [d for t, ident, d in frames if ident == 0x580 + n]
        check(all(len(d) == 8 for d in requests + answers), f"node {n}: SDO frames are 8 bytes")
        check(len(requests) == len(answers), f"node {n}: every SDO request answered ({len(requests)})")
        check(not [d for d in answers if d[0] == 0x80], f"node {n}: no SDO abort")
        check(all(i < start_at for i, (t, ident, d) in enumerate(frames) if ident == 0x600 + n),
              f"node {n}: configuration over SDO before NMT start")
        written = {}
        for d in requests:
            if d[0] & 0xE3 == 0x23:  # initiate download, expedited, size indicated
                size = 4 - ((d[0] >> 2) & 3)
                written[(d[1] | d[2] << 8, d[3])] = int.from_bytes(d[4:4 + size], "little")
        uploads = {(d[1] | d[2] << 8, d[3]) for d in requests if d[0] == 0x40}
        check({(0x1000, 0), (0x6502, 0), (0x1008, 0)} <= uploads, f"node {n}: read 0x1000, 0x6502, 0x1008")
        check(any(d[0] & 0xE0 == 0x60 for d in requests), f"node {n}: segmented upload of 0x1008 (upload segments)")
        expected = expected_configuration(n, round(cycle_s * 1e6), heartbeat_ms,
                                          machine["bus"]["following_error_window"],
                                          127 << 16 | machine["bus"]["master_heartbeat_timeout_ms"])
        for key, value in expected.items():
            check(written.get(key) == value, f"node {n}: SDO wrote 0x{key[0]:04X}:{key[1]:02X} = 0x{value:X}")
            check(drive.stored(*key) == value, f"node {n}: LocalNode holds 0x{key[0]:04X}:{key[1]:02X} = 0x{value:X}")
        check(not drive.errors, f"node {n}: PDOs matched the configured mapping {drive.errors[:3]}")

    # SYNC at the cycle rate; one RPDO per drive between consecutive SYNCs once the drive reported.
    syncs = [(i, t) for i, (t, ident, d) in enumerate(frames) if ident == 0x080]
    check(all(len(frames[i][2]) == 0 for i, t in syncs), "SYNC frames carry no data (no counter)")
    printed = dict(w.split("=", 1) for w in master.stdout.split() if "=" in w)
    sent, missed = int(printed.get("syncs", -1)), int(printed.get("missed", -1))
    check(len(syncs) == sent == cycles, f"one SYNC per master cycle ({len(syncs)} recorded, {sent} sent, "
                                        f"{cycles} cycles)")
    periods = sorted(b[1] - a[1] for a, b in zip(syncs, syncs[1:]))
    if len(syncs) > 1:
        # The loop wakes on an absolute schedule and skips the wake-ups it missed (the emulated VM on a
        # shared host misses many): the SYNCs span (cycles + missed - 1) periods, give or take the
        # wake-up latency of the first and the last.
        span = syncs[-1][1] - syncs[0][1]
        scheduled = (sent + missed - 1) * cycle_s
        print(f"SYNC: {len(syncs)} frames over {span:.3f} s, schedule {scheduled:.3f} s ({missed} wake-ups skipped); "
              f"interval p50 {periods[len(periods) // 2] * 1e3:.2f} ms, p99 {periods[int(len(periods) * 0.99)] * 1e3:.2f} ms, "
              f"max {periods[-1] * 1e3:.2f} ms")
        check(abs(span - scheduled) < 0.25, f"SYNC on the {cycle_s * 1e3:g} ms schedule (span {span:.3f} s)")
    for n in NODES:
        first_tpdo = next((i for i, (t, ident, d) in enumerate(frames) if ident == 0x180 + n), None)
        counts = []
        for (a, _), (b, _) in zip(syncs, syncs[1:]):
            if first_tpdo is not None and a > first_tpdo:
                counts.append(sum(1 for t, ident, d in frames[a:b] if ident == 0x200 + n))
        check(bool(counts) and all(c == 1 for c in counts),
              f"node {n}: exactly one RPDO1 (0x{0x200 + n:03X}) between SYNCs ({len(counts)} cycles)")
    other_pdos = {ident for t, ident, d in frames if 0x280 <= ident < 0x580 and ident & 0x7F in NODES}
    check(not other_pdos, f"no PDOs but RPDO1/TPDO1 {sorted(hex(i) for i in other_pdos)}")

    # RPDO contents: controlword walk 6 -> 7 -> F, targets from the ramp in counts.
    for n, start in NODES.items():
        rpdos = [struct.unpack("<Hi", d) for t, ident, d in frames if ident == 0x200 + n]
        cws = [cw for cw, target in rpdos]
        walk = [cw for i, cw in enumerate(cws) if i == 0 or cw != cws[i - 1]]
        steps_in = iter(walk)
        check(all(cw in steps_in for cw in (0x0006, 0x0007, 0x000F)) and walk[-1] == 0x000F,
              f"node {n}: controlwords shutdown, switch on, enable operation {[hex(c) for c in walk]}")
        targets = [target for cw, target in rpdos]
        sign = drives_by_node[n].get("sign", 1)
        counts_per_mm = drives_by_node[n]["counts_per_unit"]
        end = start + sign * round(RAMP_MM * counts_per_mm)
        check(targets[0] == start, f"node {n}: first target {targets[0]} = position actual {start} (hold)")
        check(targets[-1] == end, f"node {n}: last target {targets[-1]} = {end} (ramp of {RAMP_MM} mm)")
        # The ramp is a function of the cycle's place on the schedule: every target lies on its grid of
        # one step per period, advances by whole steps each cycle (more when the loop skipped wake-ups)
        # and is never ahead of the clock.
        after_sync, last_sync = [], None
        for t, ident, d in frames:
            if ident == 0x080:
                last_sync = t
            elif ident == 0x200 + n and last_sync is not None:
                after_sync.append((last_sync, struct.unpack("<Hi", d)[1]))
        step = round(RAMP_MM * counts_per_mm / ramp_cycles)
        ramp = [(t, sign * (target - start)) for t, target in after_sync if 0 < sign * (target - start) < end * sign - start * sign]
        check(bool(ramp) and all(k % step == 0 for t, k in ramp), f"node {n}: targets on the ramp's grid of {step} counts")
        check(all(b > a for (_, a), (_, b) in zip(ramp, ramp[1:])), f"node {n}: the ramp advances every cycle")
        if ramp:
            t0, k0 = ramp[0]
            check(all((k - k0) / step <= (t - t0) / cycle_s + 1 for t, k in ramp), f"node {n}: the ramp never runs ahead of the clock")
        drive = drives[n - 1]
        check(drive.ramp_applied and drive.ramp_applied[-1][1] == end, f"node {n}: the LocalNode applied the last target")

    # Heartbeats from both drives, at their 100 ms producer time, Operational after the start.
    for n in NODES:
        beats = [t for i, (t, ident, d) in enumerate(frames) if ident == 0x700 + n and d == b"\x05" and i > start_at]
        gaps = [b - a for a, b in zip(beats, beats[1:])]
        period = heartbeat_ms / 1000
        run = frames[-1][0] - frames[start_at][0]
        # Python's heartbeat thread jitters in the emulated VM; the master's consumer (1.5 periods) is
        # what faults a silent drive, and it did not fault.
        check(len(beats) >= 0.5 * run / period and max(gaps, default=0) < 2.5 * period,
              f"node {n}: Operational heartbeats, {len(beats)} in {run:.1f} s at {heartbeat_ms} ms "
              f"(gaps {min(gaps, default=0) * 1e3:.0f}..{max(gaps, default=0) * 1e3:.0f} ms)")



if __name__ == "__main__":
    sys.exit(main())
