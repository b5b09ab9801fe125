"""The parameter file on nurbsd-sim (the shipped gantry, G54 at machine X 300): an MDI G10 L2 survives a SIGKILL
of the daemon, and the restarted daemon's G54 job goes where it says; a damaged file names its line and no
job runs from it. The machine's X is its first joint in the status (a gantry's X motor, machine coordinates)."""
import tempfile
import time
import unittest
from pathlib import Path

from nurbsd_dds import Client, Daemon, test_arguments

ARGS, UNITTEST_ARGV = test_arguments()
MACHINE = "gantry-kept"
STATES = {"idle", "loaded", "running", "paused", "done", "aborted", "fault", "jogging", "mdi"}
KEEPING = '\n[interpreter]\nparameter_file = "kept.var"\n'


class ParameterFile(unittest.TestCase):
    def setUp(self):
        self.root = tempfile.TemporaryDirectory(prefix="nurbsd-kept-")
        self.folder = Path(self.root.name)
        self.programs = self.folder / "programs"
        self.programs.mkdir()
        (self.programs / "g54.ngc").write_text("G54 G0 X0\nM2\n")
        self.client = Client(ARGS.domain)
        self.daemon = None

    def tearDown(self):
        if self.daemon and self.daemon.process.poll() is None:
            self.daemon.stop()
        self.root.cleanup()

    def start_daemon(self):
        self.daemon = Daemon(ARGS.nurbsd_sim, MACHINE, ARGS.domain, self.programs, folder=self.folder,
                             machine_extra=KEEPING)

    def reply(self, verb, argument=""):
        # A dead daemon's last status may linger in discovery: only a reply is this daemon's.
        deadline = time.monotonic() + 60
        while True:
            try:
                return self.client.request(MACHINE, verb, argument, timeout=20)
            except AssertionError:
                if time.monotonic() > deadline:
                    raise AssertionError(f"no reply to {verb}:\n{self.daemon.log()}")

    def wait_done(self, program):
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            status = self.client.wait_state(MACHINE, STATES)
            if status.state == "done" and status.program.endswith(program):
                return status
            self.assertNotEqual(status.state, "fault", status.error)
            time.sleep(0.05)
        raise AssertionError(f"{program} not done:\n{self.daemon.log()}")

    def test_an_mdi_work_offset_survives_a_kill(self):
        self.start_daemon()
        mdi = self.reply("mdi", "G10 L2 P1 X312.5")
        self.assertTrue(mdi.accepted, mdi.message)
        kept = self.folder / "kept.var"
        deadline = time.monotonic() + 20
        while not (kept.exists() and "5221 312.5\n" in kept.read_text()) and time.monotonic() < deadline:
            time.sleep(0.05)
        self.daemon.process.kill()  # SIGKILL: nothing written on the way out
        self.daemon.process.wait(10)
        self.assertIn("5221 312.5\n", kept.read_text())
        self.start_daemon()
        load = self.reply("load", "g54.ngc")
        self.assertTrue(load.accepted, load.message)
        start = self.reply("start")
        self.assertTrue(start.accepted, start.message)
        status = self.wait_done("g54.ngc")
        # G54 X0 is machine X 312.5 (the machine file's 300 without the kept G10).
        self.assertAlmostEqual(status.joints[0], 312.5, delta=1e-3)
        self.assertIn(f"offsets and homes kept in {kept}", self.daemon.log())

    def test_a_damaged_file_refuses_jobs_naming_its_line(self):
        (self.folder / "kept.var").write_text("5221 300\n5222 three hundred\n")
        self.start_daemon()
        load = self.reply("load", "g54.ngc")
        self.assertFalse(load.accepted)
        self.assertIn("kept.var:2: expected the value of #5222", load.message)
        mdi = self.reply("mdi", "G0 X1")
        self.assertFalse(mdi.accepted)
        self.assertIn("kept.var:2:", mdi.message)
        self.assertEqual((self.folder / "kept.var").read_text(), "5221 300\n5222 three hundred\n")


if __name__ == "__main__":
    unittest.main(argv=[__file__] + UNITTEST_ARGV)
