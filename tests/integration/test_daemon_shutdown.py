"""SIGTERM stops nurbsd in order; bad command lines and a machine file nurbsd cannot run stop it at once."""
import re
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

from nurbsd_dds import GANTRY, Client, Daemon, machine_file_named, make_programs, test_arguments

ARGS, UNITTEST_ARGV = test_arguments()


class Shutdown(unittest.TestCase):
    def setUp(self):
        self.root = tempfile.TemporaryDirectory(prefix="nurbsd-programs-")
        self.programs = make_programs(self.root.name)

    def tearDown(self):
        self.root.cleanup()

    def test_sigterm_mid_job_aborts_it_and_exits_cleanly(self):
        daemon = Daemon(ARGS.daemon, "mill", ARGS.domain, self.programs, line_ms=200)
        client = Client(ARGS.domain)
        client.wait_for(["mill"])
        self.assertTrue(client.request("mill", "load", "square.ngc").accepted)
        self.assertTrue(client.request("mill", "start").accepted)
        client.wait_state("mill", {"running"})
        log_before_stop = daemon.log_path
        log_text = None
        try:
            daemon.process.send_signal(15)
            self.assertEqual(daemon.process.wait(10), 0)
            log_text = log_before_stop.read_text()
        finally:
            daemon.stop()
        self.assertEqual(client.wait_state("mill", {"aborted"}).program, "square.ngc",
                         "the last status says the job was aborted")
        self.assertIn("stopping: aborting job 'square.ngc'", log_text)
        self.assertIn("stopped", log_text)

    def test_sigterm_when_idle(self):
        daemon = Daemon(ARGS.daemon, "mill", ARGS.domain, self.programs)
        Client(ARGS.domain).wait_for(["mill"])
        self.assertEqual(daemon.stop(), 0)

    def test_under_systemd_lines_carry_their_syslog_priority(self):
        daemon = Daemon(ARGS.daemon, "mill", ARGS.domain, self.programs, env={"JOURNAL_STREAM": "8:1234"})
        client = Client(ARGS.domain)
        client.wait_for(["mill"])
        self.assertFalse(client.request("mill", "start").accepted)
        log = daemon.log()
        self.assertEqual(daemon.stop(), 0)
        lines = log.splitlines()
        self.assertTrue(lines[0].startswith("<4>DDS Security OFF (--insecure)"), lines[0])  # NURBSD_INSECURE, logged
        # Then the start-up lines (the run marker's state directory, the machine), each with its priority.
        self.assertTrue(any(line.startswith("<6>machine 'mill' (") for line in lines[1:]), log)
        self.assertTrue(all(re.match(r"<[0-7]>", line) for line in lines), log)
        self.assertTrue(any(line.startswith("<4>command ") and "start refused" in line for line in lines), log)

    def run_daemon(self, binary, *args):
        return subprocess.run([binary, *args], capture_output=True, text=True, timeout=30)

    def test_refuses_bad_command_lines(self):
        machine = Path(self.root.name) / "m.toml"
        machine.write_text('name = "m"\n')
        bad_name = Path(self.root.name) / "bad.toml"
        bad_name.write_text(machine_file_named("two words"))
        no_name = Path(self.root.name) / "none.toml"
        no_name.write_text('kind = "gantry_xyz"\n')
        cases = [
            (["--machine", str(machine), "--programs", str(self.programs), "--bus", "can0"], "expected 'sim' or 'socketcan:IFACE'"),
            (["--machine", str(bad_name), "--programs", str(self.programs)], "key 'name': 'two words' is not a machine name"),
            (["--machine", str(no_name), "--programs", str(self.programs)], f"{no_name}:1:1: name: missing; expected the machine name"),
            (["--machine", str(machine), "--programs", str(Path(self.root.name) / "absent")], "--programs"),
            (["--programs", str(self.programs)], "--machine is required"),
        ]
        for args, message in cases:
            result = self.run_daemon(ARGS.daemon, *args)
            self.assertNotEqual(result.returncode, 0, args)
            self.assertIn(message, result.stdout + result.stderr, args)

    def test_shipped_nurbsd_refuses_a_machine_file_without_kinematics(self):
        machine = Path(self.root.name) / "m.toml"
        machine.write_text('name = "m"\n')
        result = self.run_daemon(ARGS.nurbsd, "--machine", str(machine), "--programs", str(self.programs),
                                 "--domain", str(ARGS.domain))
        self.assertEqual(result.returncode, 1)
        self.assertIn(f"{machine}:1:1: kind: missing", result.stdout)

    def test_shipped_nurbsd_has_no_simulated_drives(self):
        # The production daemon links no drive simulator: `--bus sim` is nurbsd-sim's.
        result = self.run_daemon(ARGS.nurbsd, "--machine", str(GANTRY), "--programs", str(self.programs),
                                 "--domain", str(ARGS.domain), "--bus", "sim")
        self.assertEqual(result.returncode, 1)
        self.assertIn("machine 'gantry-xyz': no job executor: --bus sim:", result.stdout)
        self.assertIn("nurbsd-sim", result.stdout)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0], *UNITTEST_ARGV])
