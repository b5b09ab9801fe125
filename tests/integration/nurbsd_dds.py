"""An independent nurbsd client on the Cyclone DDS Python binding, and a daemon launcher.

The types below are written from the public contract in issue 8 (hal/dds/nurbsd.idl), not taken
from nurbsd's code: if they stop matching what the daemon speaks, these tests fail.
"""
import argparse
import os
import random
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
from cyclonedds.pub import DataWriter
from cyclonedds.sub import DataReader
from cyclonedds.topic import Topic
from cyclonedds.util import duration


# Other test runs on this host (other checkouts) may use the same domain ids: a discovery tag of
# this test process, inherited by the daemons and nurbsctl it starts, keeps them apart.
os.environ["CYCLONEDDS_URI"] = (os.environ.get("CYCLONEDDS_URI", "")
                                + f",<Discovery><Tag>nurbsd-test-{os.getpid()}</Tag></Discovery>").lstrip(",")


@dataclass
@annotate.final
class Command(IdlStruct, typename="nurbsd::Command"):
    machine: str
    annotate.key("machine")
    id: types.uint64
    verb: str
    argument: str
    client: str


@dataclass
@annotate.final
class Reply(IdlStruct, typename="nurbsd::Reply"):
    machine: str
    annotate.key("machine")
    id: types.uint64
    accepted: bool
    message: str


@dataclass
@annotate.final
class Status(IdlStruct, typename="nurbsd::Status"):
    machine: str
    annotate.key("machine")
    state: str
    program: str
    line: types.int32
    progress: types.float64
    position: types.array[types.float64, 3]
    joints: types.sequence[types.float64]
    feed_mm_s: types.float64
    feed_override: types.float64
    cycles: types.uint64
    overruns: types.uint64
    max_cycle_us: types.float64
    error: str
    stop: str
    spindle_commanded_rpm: types.float64
    spindle_actual_rpm: types.float64
    spindle_direction: str
    spindle_at_speed: bool
    spindle_override: types.float64
    mist: bool
    flood: bool
    outputs: types.uint32
    optional_stop: bool
    tool: types.int32


def test_arguments():
    """The command line ctest passes: --daemon --nurbsctl --nurbsd --domain; the rest goes to unittest."""
    parser = argparse.ArgumentParser()
    parser.add_argument("--daemon", required=True, help="nurbsd-scripted")
    parser.add_argument("--nurbsctl", required=True)
    parser.add_argument("--nurbsd", required=True, help="the shipped nurbsd")
    parser.add_argument("--domain", type=int, required=True)
    return parser.parse_known_args()


class Client:
    """Commands and status of any number of machines on one domain."""

    def __init__(self, domain, name="python-test-client"):
        self.name = name
        self.participant = DomainParticipant(domain)
        reliable = Policy.Reliability.Reliable(max_blocking_time=duration(seconds=1))
        command_topic = Topic(self.participant, "nurbsd_command", Command)
        reply_topic = Topic(self.participant, "nurbsd_reply", Reply)
        status_topic = Topic(self.participant, "nurbsd_status", Status)
        # Endpoint discovery, seen on the builtin topics (no listeners: their callbacks can run
        # into an entity being deleted).
        self.subscriptions = BuiltinDataReader(self.participant, BuiltinTopicDcpsSubscription)
        self.publications = BuiltinDataReader(self.participant, BuiltinTopicDcpsPublication)
        self.commands = DataWriter(
            self.participant, command_topic, qos=Qos(reliable, Policy.Durability.Volatile, Policy.History.KeepAll))
        self.replies = DataReader(
            self.participant, reply_topic,
            qos=Qos(reliable, Policy.Durability.TransientLocal, Policy.History.KeepAll))
        self.status = DataReader(
            self.participant, status_topic,
            qos=Qos(reliable, Policy.Durability.TransientLocal, Policy.History.KeepAll))
        self.latest = {}          # machine -> newest Status
        self.status_log = []      # (machine, state, source timestamp ns) of every status taken
        self.reply_log = []       # every Reply taken

    def poll(self):
        for sample in self.status.take(N=1000):
            if not sample.sample_info.valid_data:
                continue
            self.latest[sample.machine] = sample
            self.status_log.append((sample.machine, sample.state, sample.sample_info.source_timestamp))
        for reply in self.replies.take(N=1000):
            if reply.sample_info.valid_data:
                self.reply_log.append(reply)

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
        both = owners(self.subscriptions, "nurbsd_command") & owners(self.publications, "nurbsd_reply")
        return len(both - {ours})

    def send(self, machine, verb, argument=""):
        command_id = random.getrandbits(64)
        self.commands.write(Command(machine=machine, id=command_id, verb=verb, argument=argument,
                                    client=self.name))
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


class Daemon:
    """nurbsd-scripted for one machine, in a temp folder with its own program directory."""

    def __init__(self, binary, machine, domain, programs, line_ms=50, extra_args=(), env=None):
        self.folder = tempfile.TemporaryDirectory(prefix=f"nurbsd-{machine}-")
        folder = Path(self.folder.name)
        self.machine_file = folder / f"{machine}.toml"
        self.machine_file.write_text(f'name = "{machine}"\nkind = "gantry_xyz"\n')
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
