"""The parameter file and the tool table file on nurbsd-sim (the shipped gantry, G54 at machine (300, 300, -75),
tool 1 50 mm long): an MDI G10 L2 survives a SIGKILL of the daemon, and the restarted daemon's G54 job goes where
it says; a damaged file names its line and no job runs from it; a job's G10 L1 is the next job's tool length,
and a job's G55 the next job's system (LinuxCNC's #5220), also after a restart. The machine's X is its first
joint in the status (a gantry's X motor, machine coordinates), its Z the fourth with the sign turned (the Z
motor counts downwards: joint = -machine Z)."""
import tempfile
import time
import unittest
from pathlib import Path

from nurbsd_dds import Client, Daemon, test_arguments

ARGS, UNITTEST_ARGV = test_arguments()
MACHINE = "gantry-kept"
STATES = {"idle", "loaded", "running", "paused", "done", "aborted", "fault", "jogging", "mdi"}
KEEPING = '\n[interpreter]\nparameter_file = "kept.var"\ntool_table_file = "tool.tbl"\n'
G54_Z = -75.0


class ParameterFile(unittest.TestCase):
    def setUp(self):
        self.root = tempfile.TemporaryDirectory(prefix="nurbsd-kept-")
        self.folder = Path(self.root.name)
        self.programs = self.folder / "programs"
        self.programs.mkdir()
        (self.programs / "g54.ngc").write_text("G54 G0 X0\nM2\n")
        (self.programs / "g43.ngc").write_text("G54 G43 H1 G0 Z0\nM2\n")
        (self.programs / "g10l1.ngc").write_text("G10 L1 P1 Z30\nM2\n")
        # G55 at machine (200, 250, -75), selected, and no M2 (which would go back to G54, as LinuxCNC's).
        (self.programs / "g55.ngc").write_text("G10 L2 P2 X200 Y250 Z-75\nG55\nG0 X10\n")
        (self.programs / "xy0.ngc").write_text("G0 X0 Y0\nM2\n")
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

    def run_job(self, program):
        for verb, argument in (("load", program), ("start", "")):
            reply = self.reply(verb, argument)
            self.assertTrue(reply.accepted, f"{verb} {program}: {reply.message}")
        return self.wait_done(program)

    def jog_to_machine_x(self, jog, x):
        reply = self.reply("jog", jog)
        self.assertTrue(reply.accepted, reply.message)
        deadline = time.monotonic() + 30
        status = None
        while time.monotonic() < deadline:
            status = self.client.wait_state(MACHINE, STATES)
            if status.state in ("idle", "done") and abs(status.joints[0] - x) < 1e-3:
                return
            time.sleep(0.05)
        raise AssertionError(f"jog {jog} ended at X {status.joints[0]}, not {x}:\n{self.daemon.log()}")

    def restart(self):
        self.assertEqual(self.daemon.stop(), 0, self.daemon.log())
        self.start_daemon()

    def test_a_jobs_tool_length_holds_for_the_next_job_and_after_a_restart(self):
        self.start_daemon()
        # G54 Z0 with tool 1's offset: machine Z = -75 + length, the Z joint its negative.
        self.assertAlmostEqual(self.run_job("g43.ngc").joints[3], -(G54_Z + 50.0), delta=1e-3)
        self.run_job("g10l1.ngc")
        table = self.folder / "tool.tbl"
        changed = f"program 'g10l1.ngc' changed tool 1: Z30 D6 (was Z50 D6); kept in {table}"
        deadline = time.monotonic() + 20
        while changed not in self.daemon.log() and time.monotonic() < deadline:
            time.sleep(0.05)
        self.assertIn(changed, self.daemon.log())
        self.assertEqual(table.read_text(), "T1 P1 Z30 D6\nT2 P2 Z75 D3\n")
        self.assertAlmostEqual(self.run_job("g43.ngc").joints[3], -(G54_Z + 30.0), delta=1e-3)
        self.restart()
        self.assertAlmostEqual(self.run_job("g43.ngc").joints[3], -(G54_Z + 30.0), delta=1e-3)
        self.assertIn(f"tool table kept in {table} (2 tools read", self.daemon.log())

    def test_a_jobs_coordinate_system_holds_for_the_next_job_and_after_a_restart(self):
        self.start_daemon()
        self.assertAlmostEqual(self.run_job("g55.ngc").joints[0], 210.0, delta=1e-3)  # G55 X10
        # A jog (its own program selects G54 and ends with M2) leaves the system as the job left it.
        self.jog_to_machine_x("X 100 -10", 200.0)
        status = self.run_job("xy0.ngc")  # no G5x word: in G55, where g55.ngc left it
        self.assertAlmostEqual(status.joints[0], 200.0, delta=1e-3)
        self.assertAlmostEqual(status.joints[1], 250.0, delta=1e-3)
        self.assertAlmostEqual(self.run_job("xy0.ngc").joints[0], 300.0, delta=1e-3)  # xy0's M2: G54
        self.run_job("g55.ngc")
        self.restart()
        self.assertAlmostEqual(self.run_job("xy0.ngc").joints[0], 200.0, delta=1e-3)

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
        # A jog's target is a machine position: 12.5 mm back is machine X 300, whatever G54 is kept.
        self.jog_to_machine_x("X 100 -12.5", 300.0)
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

    def test_a_damaged_tool_table_refuses_jobs_naming_its_line(self):
        (self.folder / "tool.tbl").write_text("T1 P1 Z30 D6\nT1 P1 Z40 D6\n")
        self.start_daemon()
        load = self.reply("load", "g54.ngc")
        self.assertFalse(load.accepted)
        self.assertIn("tool.tbl:2: tool 1 again: line 1 gave it already", load.message)
        self.assertEqual((self.folder / "tool.tbl").read_text(), "T1 P1 Z30 D6\nT1 P1 Z40 D6\n")


if __name__ == "__main__":
    unittest.main(argv=[__file__] + UNITTEST_ARGV)
