"""DDS Security end to end: a cell made by tools/nurbsd-cell, daemons secured as shipped, and
independent Python clients (Cyclone's own plugins), one identity per process, on loopback.

  gantry-xyz: nurbsd-sim, the shipped daemon with simulated drives (real-time loop)
  lathe:      nurbsd-scripted
  alice operates gantry-xyz, bob operates lathe, olga observes; old's certificate has expired;
  mallory's identity and permissions come from a CA of her own.
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
import unittest
from pathlib import Path

from nurbsd_dds import machine_file_named, test_arguments

ARGS, UNITTEST_ARGV = test_arguments()
HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
GANTRY = "gantry-xyz"
LATHE = "lathe"
SUBJECT = {"alice": "CN=alice,O=nurbsd,C=NL"}


class SecuredCell(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        os.environ.pop("NURBSD_INSECURE", None)  # as shipped: secured
        cls.root = Path(tempfile.mkdtemp(prefix="nurbsd-security-"))
        cls.cell = cls.root / "cell"
        subprocess.run([ROOT / "tools" / "nurbsd-cell", cls.cell, "--domain", str(ARGS.domain),
                        f"daemon:{GANTRY}", f"daemon:{LATHE}", f"operator:alice={GANTRY}", f"operator:bob={LATHE}",
                        "observer:olga", "--expired", f"operator:old={GANTRY}",
                        "--foreign", f"operator:mallory={GANTRY}"], check=True, capture_output=True)
        programs = cls.root / "programs"
        programs.mkdir()
        shutil.copy(ROOT / "machines" / "samples" / "sample-mix.ngc", programs)
        (programs / "square.ngc").write_text("".join(f"G1 X{i} Y{i} F600\n" for i in range(1, 11)))
        lathe_file = cls.root / "lathe.toml"
        lathe_file.write_text(machine_file_named(LATHE))
        cls.logs = {}
        cls.daemons = {}
        for name, binary, machine_file, env in (
                (GANTRY, ARGS.nurbsd_sim, ROOT / "machines" / "gantry-xyz.toml", {}),
                (LATHE, ARGS.daemon, lathe_file, {"NURBSD_SCRIPTED_LINE_MS": "50"})):
            cls.logs[name] = cls.root / f"{name}.log"
            with open(cls.logs[name], "wb") as log:
                cls.daemons[name] = subprocess.Popen(
                    [binary, "--machine", str(machine_file), "--programs", str(programs), "--domain",
                     str(ARGS.domain), "--bus", "sim", "--identity", str(cls.cell / f"nurbsd-{name}")],
                    stdout=log, stderr=subprocess.STDOUT, env=dict(os.environ, **env))
        cls.addClassCleanup(cls.stop_daemons)  # also when a daemon does not come up
        for name in (GANTRY, LATHE):
            seen = cls.probe("olga", name, "status", status_only=True, timeout=30)
            assert seen.get("status") == "idle", f"{name} not up: {seen}\n{cls.logs[name].read_text()}"

    @classmethod
    def stop_daemons(cls):
        codes = {}
        for name, daemon in cls.daemons.items():
            daemon.terminate()
            try:
                codes[name] = daemon.wait(30)
            except subprocess.TimeoutExpired:
                daemon.kill()
                codes[name] = "killed"
        shutil.rmtree(cls.root, ignore_errors=True)
        assert all(c == 0 for c in codes.values()), codes

    @classmethod
    def probe(cls, identity, machine, action, *args, status_only=False, timeout=5.0, daemon_pid=None):
        folder = "none" if identity == "none" else str(cls.cell / identity)
        command = [sys.executable, str(HERE / "security_probe.py"), "--domain", str(ARGS.domain), "--identity",
                   folder, "--machine", machine, "--timeout", str(timeout), action, *args]
        if status_only:
            command.insert(-1 - len(args), "--status-only")
        if daemon_pid:
            command[-1 - len(args):-1 - len(args)] = ["--daemon-pid", str(daemon_pid)]
        done = subprocess.run(command, capture_output=True, text=True, timeout=300)
        lines = done.stdout.strip().splitlines()
        assert lines, f"probe {identity} {action}: no output\n{done.stderr}"
        return json.loads(lines[-1])

    def state_of(self, machine):
        return self.probe("olga", machine, "status", status_only=True)["status"]

    def test_1_no_identity_sees_nothing_and_commands_nothing(self):
        got = self.probe("none", GANTRY, "command", "load", "square.ngc", timeout=3)
        self.assertIsNone(got.get("status"), got)
        self.assertIsNone(got.get("reply"), got)
        self.assertEqual(self.state_of(GANTRY), "idle")

    def test_2_foreign_ca_sees_nothing_and_commands_nothing(self):
        got = self.probe("mallory", GANTRY, "command", "load", "square.ngc", timeout=3)
        self.assertIsNone(got.get("status"), got)
        self.assertIsNone(got.get("reply"), got)
        self.assertEqual(self.state_of(GANTRY), "idle")

    def test_3_expired_identity_is_refused(self):
        got = self.probe("old", GANTRY, "command", "load", "square.ngc", timeout=3)
        self.assertIn("refused", got)  # Cyclone refuses to create the participant at all
        self.assertEqual(self.state_of(GANTRY), "idle")

    def test_4_observer_sees_status_and_cannot_command(self):
        self.assertEqual(self.probe("olga", GANTRY, "status", status_only=True)["status"], "idle")
        got = self.probe("olga", GANTRY, "command", "load", "square.ngc")
        self.assertIn("NOT_ALLOWED_BY_SECURITY", got.get("refused", ""), got)
        self.assertEqual(self.state_of(GANTRY), "idle")

    def test_5_operator_of_one_machine_cannot_command_another(self):
        got = self.probe("alice", LATHE, "command", "load", "square.ngc")
        self.assertIn("NOT_ALLOWED_BY_SECURITY", got.get("refused", ""), got)
        self.assertEqual(self.state_of(LATHE), "idle")
        # bob, the lathe's operator, may; and the daemon names him from his certificate
        got = self.probe("bob", LATHE, "command", "reset")
        self.assertEqual(got["reply"]["sender"], "CN=bob,O=nurbsd,C=NL", got)
        self.assertIn("CN=bob,O=nurbsd,C=NL ('probe'): reset", self.logs[LATHE].read_text())

    def test_6_operator_runs_a_program_to_done(self):
        got = self.probe("alice", GANTRY, "run", "square.ngc", timeout=10)
        self.assertEqual(got["load"]["sender"], SUBJECT["alice"], got)
        self.assertTrue(got["load"]["accepted"] and got["start"]["accepted"], got)
        self.assertEqual(got["end"], "done", got)
        self.assertEqual(self.probe("alice", GANTRY, "command", "reset")["reply"]["accepted"], True)

    def test_7_bad_input_on_the_secured_channel(self):
        got = self.probe("alice", GANTRY, "bad-input")
        self.assertIn("malformed command: argument holds control character 0x0a", got["control"]["message"], got)
        self.assertFalse(got["stale"]["accepted"], got)
        self.assertIn("stale", got["stale"]["message"], got)
        self.assertEqual(got["replay_replies"], 1, got)
        self.assertEqual(got["oversized_replies"], 0, got)
        self.assertTrue(got["after"]["accepted"], got)  # still answering
        self.assertEqual(self.state_of(GANTRY), "idle")

    def test_8_flood_while_a_job_runs(self):
        got = self.probe("alice", GANTRY, "flood", "sample-mix.ngc", timeout=10, daemon_pid=self.daemons[GANTRY].pid)
        log = self.logs[GANTRY].read_text()
        taken = [line for line in log.splitlines() if ": abort taken " in line]
        got["abort_taken_in_daemon"] = taken[-1].split(": abort ")[-1] if taken else None
        print("flood:", json.dumps(got), file=sys.stderr)  # the figures for the README (timing is not asserted)
        self.assertTrue(got["start"]["accepted"], got)
        self.assertIsNotNone(got["abort"], got)  # the abort is answered through the flood...
        if got["abort"]["accepted"]:
            self.assertEqual(got["end"], "aborted", got)  # ...and stops the job
        else:  # the job ended before it: on an overloaded host, a following-error fault; never still running
            self.assertRegex(got["abort"]["message"], "refused in state (fault|done)", got)
        self.assertEqual(got["flood_answered"], got["flood_written"], got)  # every command answered...
        self.assertEqual(got["flood_answered_twice"], 0, got)                # ...exactly once
        self.assertGreater(got["flood_rate_limited"], 0, got)
        self.assertLess(got["rss_kb_after"] - got["rss_kb_before"], 32 * 1024, got)  # bounded
        self.assertTrue(self.probe("alice", GANTRY, "command", "reset")["reply"]["accepted"])
        self.assertEqual(self.state_of(GANTRY), "idle")

if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0], *UNITTEST_ARGV], verbosity=2)
