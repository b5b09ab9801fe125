"""An independent nurbsd client on the Cyclone DDS Python binding, and a daemon launcher.

The types below are written from the public contract (issue 8, and issue 16's v2: bounded strings,
topics nurbsd_v2_*, one partition per machine), not taken from nurbsd's code: if they stop
matching what the daemon speaks, these tests fail.
"""
import argparse
import ctypes
import os
import random
import re
import signal
import subprocess
import tempfile
import time
import unittest
from dataclasses import dataclass
from pathlib import Path

import cyclonedds.idl.annotations as annotate
import cyclonedds.idl.types as types
from cyclonedds.builtin import BuiltinDataReader, BuiltinTopicDcpsPublication, BuiltinTopicDcpsSubscription
from cyclonedds.core import Qos, Policy
from cyclonedds.domain import DomainParticipant
from cyclonedds.idl import IdlStruct
from cyclonedds.pub import DataWriter, Publisher
from cyclonedds.sub import DataReader, Subscriber
from cyclonedds.topic import Topic
from cyclonedds.internal import dds_c_t, load_cyclonedds
from cyclonedds.util import duration


def publication_matched(writer):
    """How many readers `writer` is matched with (the C API: the binding has no call for it)."""
    status = dds_c_t.publication_matched_status()
    load_cyclonedds().dds_get_publication_matched_status(ctypes.c_int32(writer._ref), ctypes.byref(status))
    return status.current_count


# Other test runs on this host (other checkouts) may use the same domain ids: a discovery tag of
# this test process, inherited by the daemons and nurbsctl it starts, keeps them apart.
# A helper process started by a test (security_probe.py) keeps its test's tag.
if "<Tag>nurbsd-test-" not in os.environ.get("CYCLONEDDS_URI", ""):
    os.environ["CYCLONEDDS_URI"] = (os.environ.get("CYCLONEDDS_URI", "")
                                    + f",<Discovery><Tag>nurbsd-test-{os.getpid()}</Tag></Discovery>").lstrip(",")



# Cyclone DDS on lo only (lo has no multicast, so discovery goes unicast to localhost), as the VM tests
# run it; ctest sets the same for the tests on the host.
LOOPBACK_URI = ('<CycloneDDS><Domain id="any"><General><Interfaces><NetworkInterface name="lo"/></Interfaces>'
                "<AllowMulticast>false</AllowMulticast></General><Discovery><ParticipantIndex>auto</ParticipantIndex>"
                '<Peers><Peer address="127.0.0.1"/></Peers></Discovery></Domain></CycloneDDS>')


def use_loopback():
    """DDS on lo for this process and the daemons it starts: call it before any participant exists."""
    os.environ["CYCLONEDDS_URI"] = LOOPBACK_URI


@dataclass
@annotate.final
class Command(IdlStruct, typename="nurbsd::v2::Command"):
    machine: types.bounded_str[64]
    annotate.key("machine")
    id: types.uint64
    verb: types.bounded_str[16]
    argument: types.bounded_str[1024]
    client: types.bounded_str[128]
    lifetime_ms: types.uint32


@dataclass
@annotate.final
class Reply(IdlStruct, typename="nurbsd::v2::Reply"):
    machine: types.bounded_str[64]
    annotate.key("machine")
    id: types.uint64
    accepted: bool
    message: types.bounded_str[1024]
    sender: types.bounded_str[256]


@dataclass
@annotate.final
class Status(IdlStruct, typename="nurbsd::v2::Status"):
    machine: types.bounded_str[64]
    annotate.key("machine")
    state: types.bounded_str[16]
    program: types.bounded_str[1024]
    line: types.int32
    progress: types.float64
    position: types.array[types.float64, 3]
    joints: types.sequence[types.float64, 32]
    feed_mm_s: types.float64
    feed_override: types.float64
    cycles: types.uint64
    overruns: types.uint64
    max_cycle_us: types.float64
    error: types.bounded_str[1024]
    homed: types.bounded_str[256]
    not_homed: types.bounded_str[256]
    stop: types.bounded_str[1024]
    spindle_commanded_rpm: types.float64
    spindle_actual_rpm: types.float64
    spindle_direction: types.bounded_str[8]
    spindle_at_speed: bool
    spindle_override: types.float64
    mist: bool
    flood: bool
    outputs: types.uint32
    optional_stop: bool
    tool: types.int32


COMMAND_TOPIC, REPLY_TOPIC, STATUS_TOPIC = "nurbsd_v2_command", "nurbsd_v2_reply", "nurbsd_v2_status"


def test_arguments():
    """The command line ctest passes: --daemon --nurbsctl --nurbsd --nurbsd-sim --domain; the rest goes to unittest."""
    parser = argparse.ArgumentParser()
    parser.add_argument("--daemon", required=True, help="nurbsd-scripted")
    parser.add_argument("--nurbsctl", required=True)
    parser.add_argument("--nurbsd", required=True, help="the shipped nurbsd")
    parser.add_argument("--nurbsd-sim", required=True, help="nurbsd with --bus sim (simulated drives)")
    parser.add_argument("--domain", type=int, required=True)
    return parser.parse_known_args()


class Client:
    """Commands and status of any number of machines on one domain."""

    def __init__(self, domain, name="python-test-client", machines=("*",), qos=None, commands=True):
        """`machines`: the partitions to read ("*": all); `qos`: the participant's (DDS Security
        properties for a secured one); commands=False: status only (what an observer may)."""
        self.name = name
        self.participant = DomainParticipant(domain, qos=qos)
        self.reliable = Policy.Reliability.Reliable(max_blocking_time=duration(seconds=1))
        self.command_topic = Topic(self.participant, COMMAND_TOPIC, Command) if commands else None
        reply_topic = Topic(self.participant, REPLY_TOPIC, Reply) if commands else None
        status_topic = Topic(self.participant, STATUS_TOPIC, Status)
        # Endpoint discovery, seen on the builtin topics (no listeners: their callbacks can run
        # into an entity being deleted).
        self.subscriptions = BuiltinDataReader(self.participant, BuiltinTopicDcpsSubscription)
        self.publications = BuiltinDataReader(self.participant, BuiltinTopicDcpsPublication)
        self.writers = {}  # machine -> DataWriter in its partition
        subscriber = Subscriber(self.participant, qos=Qos(Policy.Partition(list(machines))))
        self.replies = DataReader(
            subscriber, reply_topic,
            qos=Qos(self.reliable, Policy.Durability.TransientLocal, Policy.History.KeepAll)) if reply_topic else None
        self.status = DataReader(
            subscriber, status_topic,
            qos=Qos(self.reliable, Policy.Durability.TransientLocal, Policy.History.KeepAll))
        self.latest = {}          # machine -> newest Status
        self.status_log = []      # (machine, state, source timestamp ns) of every status taken
        self.reply_log = []       # every Reply taken

    def writer(self, machine):
        if machine not in self.writers:
            publisher = Publisher(self.participant, qos=Qos(Policy.Partition([machine])))
            self.writers[machine] = DataWriter(
                publisher, self.command_topic,
                qos=Qos(self.reliable, Policy.Durability.Volatile, Policy.History.KeepAll))
            # A command written before the daemon's reader matched is lost (volatile): wait for it.
            deadline = time.monotonic() + 5.0
            while publication_matched(self.writers[machine]) == 0 and time.monotonic() < deadline:
                time.sleep(0.01)
        return self.writers[machine]

    def poll(self):
        # Until the reader is empty: after 40 s without a poll (25 Hz) one take of 1000 ends at a stale
        # status, which `latest` would then be (the VM's operator test read X before its last jog).
        while True:
            samples = self.status.take(N=1000)
            for sample in samples:
                if not sample.sample_info.valid_data:
                    continue
                self.latest[sample.machine] = sample
                self.status_log.append((sample.machine, sample.state, sample.sample_info.source_timestamp))
            if len(samples) < 1000:
                break
        while self.replies:
            replies = self.replies.take(N=1000)
            self.reply_log.extend(r for r in replies if r.sample_info.valid_data)
            if len(replies) < 1000:
                break

    def wait_for(self, machines, timeout=20.0):
        """Until every machine was heard and our command and reply endpoints matched them all."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            self.poll()
            if all(m in self.latest for m in machines) and self.daemons_discovered() >= len(machines):
                return
            time.sleep(0.02)
        raise AssertionError(f"no daemon for {machines} within {timeout} s (heard {sorted(self.latest)})")

    def daemons_discovered(self):
        """How many other participants have both a command reader and a reply writer."""
        def owners(reader, topic):
            return {e.participant_key for e in reader.read(N=1000)
                    if e.sample_info.valid_data and e.topic_name == topic}
        ours = self.participant.guid
        both = owners(self.subscriptions, COMMAND_TOPIC) & owners(self.publications, REPLY_TOPIC)
        return len(both - {ours})

    def send(self, machine, verb, argument="", lifetime_ms=10000, command_id=None, timestamp=None):
        """`timestamp`: the source timestamp to write with (ns since the epoch), to send a stale one."""
        command_id = random.getrandbits(64) if command_id is None else command_id
        sample = Command(machine=machine, id=command_id, verb=verb, argument=argument, client=self.name,
                         lifetime_ms=lifetime_ms)
        if timestamp is None:
            self.writer(machine).write(sample)
        else:
            self.writer(machine).write(sample, timestamp=timestamp)
        return command_id

    def replies_to(self, command_id):
        return [r for r in self.reply_log if r.id == command_id]

    def request(self, machine, verb, argument="", timeout=10.0):
        command_id = self.send(machine, verb, argument)
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            self.poll()
            got = self.replies_to(command_id)
            if got:
                return got[0]
            time.sleep(0.005)
        raise AssertionError(f"no reply to {verb} {argument!r} for {machine} within {timeout} s")

    def wait_state(self, machine, states, timeout=20.0):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            self.poll()
            status = self.latest.get(machine)
            if status is not None and status.state in states:
                return status
            time.sleep(0.01)
        state = self.latest[machine].state if machine in self.latest else None
        raise AssertionError(f"{machine} did not reach {states} within {timeout} s (state {state})")


GANTRY = Path(__file__).resolve().parents[2] / "machines" / "gantry-xyz.toml"


def machine_file_named(name):
    """The shipped gantry's machine file under another name: the daemon reads a whole machine file,
    even when a stand-in executor runs its jobs."""
    text, count = re.subn(r'^name = "[^"]*"', f'name = "{name}"', GANTRY.read_text(), count=1, flags=re.M)
    assert count == 1, f"{GANTRY} has no name line"
    return text


class Daemon:
    """nurbsd-scripted for one machine, in a temp folder with its own program directory."""

    def __init__(self, binary, machine, domain, programs, line_ms=50, extra_args=(), env=None, folder=None,
                 machine_extra=""):
        """folder: the daemon's folder (machine file, log), kept after stop() (a restart in it); else a
        temporary one. machine_extra: appended to the machine file."""
        self.folder = None if folder else tempfile.TemporaryDirectory(prefix=f"nurbsd-{machine}-")
        folder = Path(folder or self.folder.name)
        self.machine_file = folder / f"{machine}.toml"
        self.machine_file.write_text(machine_file_named(machine) + machine_extra)
        self.log_path = folder / "daemon.log"
        env = dict(os.environ, NURBSD_SCRIPTED_LINE_MS=str(line_ms), **(env or {}))
        with open(self.log_path, "wb") as log:
            self.process = subprocess.Popen(
                [binary, "--machine", str(self.machine_file), "--programs", str(programs), "--domain", str(domain),
                 "--bus", "sim", *extra_args],
                stdout=log, stderr=subprocess.STDOUT, env=env)

    def log(self):
        return self.log_path.read_text(errors="replace")

    def stop(self, timeout=10.0):
        """SIGTERM, then the exit status."""
        if self.process.poll() is None:
            self.process.send_signal(signal.SIGTERM)
        try:
            return self.process.wait(timeout)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()
            raise AssertionError(f"daemon did not stop on SIGTERM within {timeout} s:\n{self.log()}")
        finally:
            if self.folder:
                self.folder.cleanup()


def make_programs(root):
    """A program directory with good and bad programs, and a secret file next to it."""
    root = Path(root)
    programs = root / "programs"
    (programs / "cell").mkdir(parents=True)
    (programs / "square.ngc").write_text("".join(f"G1 X{i} Y{i}\n" for i in range(1, 21)))
    (programs / "cell" / "short.ngc").write_text("G1 X1\nG1 X2\n")
    (programs / "empty.ngc").write_text("\n   \n")
    (programs / "binary.ngc").write_bytes(b"G1 X1\n\x00\x01\x02\xff\n")
    (programs / "faulty.ngc").write_text("G1 X1\nG1 X2\n(scripted-fault: drive 2 following error)\nG1 X3\n")
    (root / "secret.ngc").write_text("G1 Z-500\n")
    (programs / "escape.ngc").symlink_to("../secret.ngc")
    (programs / "up").symlink_to("..")
    return programs


class OneDaemonTestCase(unittest.TestCase):
    """One daemon for machine MACHINE over a whole test class, and a client; each test starts idle."""
    MACHINE = "mill"
    LINE_MS = 50
    ARGS = None  # set by the test script from test_arguments()

    @classmethod
    def setUpClass(cls):
        cls.root = tempfile.TemporaryDirectory(prefix="nurbsd-programs-")
        cls.programs = make_programs(cls.root.name)
        cls.daemon = Daemon(cls.ARGS.daemon, cls.MACHINE, cls.ARGS.domain, cls.programs, line_ms=cls.LINE_MS)
        cls.client = Client(cls.ARGS.domain)
        cls.client.wait_for([cls.MACHINE])

    @classmethod
    def tearDownClass(cls):
        code = cls.daemon.stop()
        cls.root.cleanup()
        assert code == 0, f"daemon exit status {code}"

    def setUp(self):
        state = self.client.wait_state(self.MACHINE, ALL_STATES).state
        if state in ("running", "paused"):
            self.client.request(self.MACHINE, "abort")
        if state != "idle":
            self.assertTrue(self.client.request(self.MACHINE, "reset").accepted)
        self.client.wait_state(self.MACHINE, {"idle"})


ALL_STATES = {"idle", "loaded", "running", "paused", "done", "aborted", "fault"}
