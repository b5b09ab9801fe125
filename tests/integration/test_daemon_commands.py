"""Every class of refused command gets a reply saying why; every command gets exactly one reply."""
import sys
import time
import unittest

from nurbsd_dds import ALL_STATES, OneDaemonTestCase, test_arguments

ARGS, UNITTEST_ARGV = test_arguments()
MACHINE = "mill"


class DaemonCommands(OneDaemonTestCase):
    ARGS = ARGS
    LINE_MS = 30

    def accept(self, verb, argument=""):
        reply = self.client.request(MACHINE, verb, argument)
        self.assertTrue(reply.accepted, f"{verb} {argument!r}: {reply.message}")
        self.assertEqual(reply.machine, MACHINE)
        return reply

    def refuse(self, verb, argument, reason):
        reply = self.client.request(MACHINE, verb, argument)
        self.assertFalse(reply.accepted, f"{verb} {argument!r} was accepted")
        self.assertIn(reason, reply.message, f"{verb} {argument!r}")
        self.assertEqual(reply.machine, MACHINE)
        return reply

    def test_bad_state(self):
        self.refuse("start", "", "start refused in state idle: no program is loaded")
        self.refuse("pause", "", "pause refused in state idle: no job is running")
        self.refuse("resume", "", "resume refused in state idle: no job is paused")
        self.refuse("abort", "", "abort refused in state idle: no job is running")
        self.refuse("reset", "", "reset refused in state idle: already idle")
        self.accept("load", "square.ngc")
        self.accept("start")
        self.refuse("load", "square.ngc", "load refused in state running: a job is active")
        self.refuse("start", "", "the job is already running")
        self.refuse("reset", "", "a job is active: abort it first")
        self.accept("pause")
        self.refuse("pause", "", "the job is already paused")
        self.accept("abort")
        self.refuse("start", "", "start refused in state aborted: the job has ended: load a program again")

    def test_bad_path(self):
        self.refuse("load", "missing.ngc", "program 'missing.ngc': No such file or directory")
        self.refuse("load", "cell", "program 'cell': not a regular file")
        self.refuse("load", "", "load needs an argument")
        self.assertEqual(self.client.latest[MACHINE].state, "idle")

    def test_path_escape(self):
        self.refuse("load", "../secret.ngc", "'..' is refused")
        self.refuse("load", "cell/../../secret.ngc", "'..' is refused")
        self.refuse("load", str(self.programs / "square.ngc"), "absolute paths are refused")
        self.refuse("load", "/etc/passwd", "absolute paths are refused")
        self.refuse("load", "escape.ngc", "leads outside the program directory")
        self.refuse("load", "up/secret.ngc", "leads outside the program directory")
        self.assertEqual(self.client.latest[MACHINE].state, "idle")

    def test_bad_override_value(self):
        for value, reason in (("2.5", "override 2.5 is outside 0 to 2"), ("-0.1", "outside 0 to 2"),
                              ("nan", "is not a number"), ("fast", "is not a number"), ("", "needs an argument")):
            self.refuse("override", value, reason)
        self.accept("override", "1.5")
        self.client.poll()
        self.assertEqual(self.client.wait_state(MACHINE, {"idle"}).feed_override, 1.5)
        self.accept("override", "1")

    def test_unknown_verb(self):
        for verb in ("home", "LOAD", "start now", ""):
            self.refuse(verb, "", "unknown verb")
        self.refuse("start", "fast", "start: expected a line number")

    def test_malformed_program(self):
        self.refuse("load", "empty.ngc", "empty.ngc: empty program")
        self.refuse("load", "binary.ngc", "binary.ngc:2:1: control character 0x00")
        self.assertEqual(self.client.latest[MACHINE].state, "idle")

    def test_malformed_sample(self):
        with self.assertRaises(Exception):  # the v2 type bounds it (string<1024>): it cannot be written
            self.client.send(MACHINE, "load", "a" * 5000)
        self.refuse("load", "square.ngc\nFAKE LOG LINE", "malformed command: argument holds control character 0x0a")
        self.accept("load", "square.ngc")  # still answering

    def test_a_v1_client_is_told_to_upgrade(self):
        from dataclasses import dataclass
        import random
        import cyclonedds.idl.annotations as annotate
        import cyclonedds.idl.types as types
        from cyclonedds.core import Policy, Qos
        from cyclonedds.idl import IdlStruct
        from cyclonedds.pub import DataWriter
        from cyclonedds.sub import DataReader
        from cyclonedds.topic import Topic

        @dataclass
        @annotate.final
        class V1Command(IdlStruct, typename="nurbsd::Command"):
            machine: str
            annotate.key("machine")
            id: types.uint64
            verb: str
            argument: str
            client: str

        @dataclass
        @annotate.final
        class V1Reply(IdlStruct, typename="nurbsd::Reply"):
            machine: str
            annotate.key("machine")
            id: types.uint64
            accepted: bool
            message: str

        p = self.client.participant
        qos = Qos(self.client.reliable, Policy.History.KeepLast(16))
        writer = DataWriter(p, Topic(p, "nurbsd_command", V1Command), qos=qos)
        replies = DataReader(p, Topic(p, "nurbsd_reply", V1Reply),
                             qos=Qos(self.client.reliable, Policy.Durability.TransientLocal, Policy.History.KeepAll))
        command_id = random.getrandbits(64)
        deadline = time.monotonic() + 10
        got = []
        while time.monotonic() < deadline and not got:
            writer.write(V1Command(machine=MACHINE, id=command_id, verb="start", argument="", client="v1"))
            time.sleep(0.2)
            got = [r for r in replies.take(N=100) if r.sample_info.valid_data and r.id == command_id]
        self.assertTrue(got, "no v1 reply")
        self.assertFalse(got[0].accepted)
        self.assertIn("speaks DDS contract v2", got[0].message)
        self.assertEqual(self.client.wait_state(MACHINE, ALL_STATES).state, "idle")

    def test_one_reply_per_id(self):
        verbs = [("load", "cell/short.ngc"), ("home", ""), ("override", "3"), ("start", ""), ("pause", ""),
                 ("resume", ""), ("abort", ""), ("reset", ""), ("load", "../secret.ngc"), ("override", "0.5")] * 5
        ids = [self.client.send(MACHINE, verb, argument) for verb, argument in verbs]
        ghost = self.client.send("ghost", "start")  # no daemon for it: nobody answers
        deadline = time.monotonic() + 20
        while time.monotonic() < deadline and not all(self.client.replies_to(i) for i in ids):
            self.client.poll()
            time.sleep(0.01)
        time.sleep(0.5)  # any duplicate would have arrived by now
        self.client.poll()
        for command_id, (verb, argument) in zip(ids, verbs):
            self.assertEqual(len(self.client.replies_to(command_id)), 1, f"{verb} {argument!r}")
        self.assertEqual(self.client.replies_to(ghost), [])
        self.accept("override", "1")

    def test_job_through_every_state(self):
        self.accept("load", "square.ngc")
        self.assertEqual(self.client.wait_state(MACHINE, {"loaded"}).program, "square.ngc")
        self.assertEqual(self.accept("start").message, "now running")
        self.accept("pause")
        paused = self.client.wait_state(MACHINE, {"paused"})
        time.sleep(0.2)
        self.client.poll()
        self.assertEqual(self.client.latest[MACHINE].progress, paused.progress, "a paused job does not advance")
        self.accept("resume")
        self.accept("override", "2")
        done = self.client.wait_state(MACHINE, {"done"})
        self.assertEqual(done.progress, 1.0)
        self.assertEqual(done.line, 20)
        self.assertEqual(done.error, "")
        self.accept("override", "1")

    def test_fault_is_left_only_by_reset(self):
        self.accept("load", "faulty.ngc")
        self.accept("start")
        fault = self.client.wait_state(MACHINE, {"fault"})
        self.assertEqual(fault.error, "line 3: drive 2 following error")
        self.assertEqual(fault.line, 3)
        for verb, argument in (("start", ""), ("load", "square.ngc"), ("abort", ""), ("override", "1")):
            self.refuse(verb, argument, "in fault (line 3: drive 2 following error): reset first")
        self.assertEqual(self.accept("reset").message, "now idle")
        idle = self.client.wait_state(MACHINE, {"idle"})
        self.assertEqual(idle.error, "")


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0], *UNITTEST_ARGV])
