"""The operator's verbs on nurbsd-sim (the shipped daemon with simulated drives, gantry-xyz) through nurbsctl and the
independent DDS client: jogs (incremental, continuous with its dead-man), MDI, e-stop, and every bad
argument refused with the reason while nothing moves."""
import subprocess
import tempfile
import time
import unittest
from pathlib import Path

from nurbsd_dds import Client, test_arguments

ARGS, UNITTEST_ARGV = test_arguments()
ROOT = Path(__file__).resolve().parents[2]
MACHINE_FILE = ROOT / "machines" / "gantry-xyz.toml"
MACHINE = "gantry-xyz"
STATES = {"idle", "loaded", "running", "paused", "done", "aborted", "fault", "jogging", "mdi"}


class Operator(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.root = tempfile.TemporaryDirectory(prefix="nurbsd-operator-")
        programs = Path(cls.root.name) / "programs"
        programs.mkdir()
        (programs / "long.ngc").write_text("G21 G90 G54 G64\nG1 X-200 Y0 F9000\nG1 X200\nG1 X-200\nM2\n")
        cls.log_path = Path(cls.root.name) / "nurbsd.log"
        with open(cls.log_path, "wb") as log:
            cls.daemon = subprocess.Popen(
                [ARGS.nurbsd_sim, "--machine", str(MACHINE_FILE), "--programs", str(programs), "--domain", str(ARGS.domain),
                 "--bus", "sim"], stdout=log, stderr=subprocess.STDOUT)
        cls.client = Client(ARGS.domain)
        cls.client.wait_for([MACHINE])

    @classmethod
    def tearDownClass(cls):
        cls.daemon.terminate()
        code = cls.daemon.wait(20)
        log = cls.log_path.read_text(errors="replace")
        cls.root.cleanup()
        assert code == 0, f"nurbsd exit status {code}:\n{log}"

    def setUp(self):
        state = self.client.wait_state(MACHINE, STATES).state
        if state != "idle":
            self.client.request(MACHINE, "abort")
            self.client.request(MACHINE, "reset")
        self.client.wait_state(MACHINE, {"idle"})

    def ctl(self, *args):
        return subprocess.run([ARGS.nurbsctl, "--domain", str(ARGS.domain), "--machine", MACHINE, "--timeout", "10",
                               *args], capture_output=True, text=True, timeout=60)

    def position(self):
        return self.client.wait_state(MACHINE, STATES).position

    def test_incremental_and_continuous_jogs_and_mdi(self):
        x0 = self.position()[0]
        done = self.ctl("jog", "X", "100", "--distance", "20")
        self.assertEqual(done.returncode, 0, done.stdout + done.stderr)
        self.assertAlmostEqual(self.position()[0], x0 + 20, delta=1e-6)
        # Continuous for 0.5 s at 50 mm/s: about 25 mm and the ramp's stop, then idle again.
        began = time.monotonic()
        held = self.ctl("jog", "X", "-50", "--for", "0.5")
        self.assertEqual(held.returncode, 0, held.stdout + held.stderr)
        self.assertLess(time.monotonic() - began, 5.0)
        # (a host too loaded to send the keep-alive every 40 ms stops the jog earlier: never later)
        moved = x0 + 20 - self.position()[0]
        self.assertGreater(moved, 2.0)
        self.assertLess(moved, 40.0)
        self.assertEqual(self.client.wait_state(MACHINE, STATES).state, "idle")
        # MDI, modal between commands.
        for lines, dx in ((["G91 G1 X5 F1200"], 5.0), (["X-2", "X-1"], -3.0)):
            before = self.position()[0]
            mdi = self.ctl("mdi", *lines)
            self.assertEqual(mdi.returncode, 0, mdi.stdout + mdi.stderr)
            self.assertAlmostEqual(self.position()[0], before + dx, delta=1e-6)

    def test_bad_arguments_are_refused_with_the_reason_and_nothing_moves(self):
        before = self.position()
        for verb, argument, reason in (("jog", "Q 10", "unknown axis 'Q'"),
                                       ("jog", "X nan", "finite"),
                                       ("jog", "X 10 nan", "finite"),
                                       ("jog", "X 10 1000", "beyond its soft limit"),
                                       ("jog", "", "needs an argument"),
                                       ("mdi", "G1 X10 F600 | G1 X20 Q5", "mdi:2:"),
                                       ("mdi", "G90 G1 X295 F600", "soft limit"),
                                       ("estop", "now", "takes no argument")):
            reply = self.client.request(MACHINE, verb, argument)
            self.assertFalse(reply.accepted, f"{verb} {argument}")
            self.assertIn(reason, reply.message, f"{verb} {argument}")
        result = self.ctl("jog", "Q", "10")
        self.assertEqual(result.returncode, 2, result.stdout + result.stderr)
        self.assertIn("unknown axis 'Q'", result.stderr)
        time.sleep(0.2)
        self.assertEqual(self.position(), before)

    def test_estop_mid_move_latches_fault_until_reset(self):
        self.assertTrue(self.client.request(MACHINE, "load", "long.ngc", timeout=20).accepted)
        self.assertTrue(self.client.request(MACHINE, "start").accepted)
        self.client.wait_state(MACHINE, {"running"})
        time.sleep(0.3)
        stop = self.ctl("estop")
        self.assertEqual(stop.returncode, 0, stop.stdout + stop.stderr)
        status = self.client.wait_state(MACHINE, {"fault"})
        self.assertEqual(status.error, "e-stop")
        for verb, argument in (("start", ""), ("jog", "X 10 1"), ("mdi", "G1 X1")):
            self.assertFalse(self.client.request(MACHINE, verb, argument).accepted, verb)
        self.assertTrue(self.client.request(MACHINE, "estop").accepted, "an e-stop is never refused")
        reply = self.client.request(MACHINE, "reset", timeout=20)
        self.assertTrue(reply.accepted, reply.message)
        self.client.wait_state(MACHINE, {"idle"})


if __name__ == "__main__":
    unittest.main(argv=[__file__] + UNITTEST_ARGV)
