"""Homing on nurbsd-sim (the shipped daemon, simulated drives with homing mode), gantry-xyz made to require it:
start and MDI refused until homed with the reason, `nurbsctl home Z` then `home` for the rest (the drives run
their CiA 402 limit-switch methods to the simulated switches at the machine file's home positions), the status
naming the homed joints, then the program runs."""
import subprocess
import tempfile
import unittest
from pathlib import Path

from nurbsd_dds import Client, test_arguments

ARGS, UNITTEST_ARGV = test_arguments()
ROOT = Path(__file__).resolve().parents[2]
MACHINE = "gantry-xyz"
STATES = {"idle", "loaded", "running", "paused", "done", "aborted", "fault", "jogging", "mdi", "homing"}
# Where the machine file puts each joint's home (the switch's edge); the drive stops past it by the
# zero speed's braking distance (2 mm/s at 1000 mm/s^2: 2 um) and the position loop's lag.
HOME = {"X": 10.0, "Y1": 10.0, "Y2": 590.0, "Z": 0.0}
JOINTS = ["X", "Y1", "Y2", "Z"]


class Homing(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.root = tempfile.TemporaryDirectory(prefix="nurbsd-homing-")
        root = Path(cls.root.name)
        text = (ROOT / "machines" / "gantry-xyz.toml").read_text()
        assert "[homing]\nrequired = false\n" in text
        machine_file = root / "gantry-xyz.toml"
        machine_file.write_text(text.replace("[homing]\nrequired = false\n", "[homing]\nrequired = true\n"))
        programs = root / "programs"
        programs.mkdir()
        (programs / "short.ngc").write_text("G21 G90 G54\nG0 X0 Y0 Z0\nG1 X20 F3000\nM2\n")
        cls.log_path = root / "nurbsd.log"
        with open(cls.log_path, "wb") as log:
            cls.daemon = subprocess.Popen(
                [ARGS.nurbsd_sim, "--machine", str(machine_file), "--programs", str(programs), "--domain", str(ARGS.domain),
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

    def ctl(self, *args):
        return subprocess.run([ARGS.nurbsctl, "--domain", str(ARGS.domain), "--machine", MACHINE, "--timeout", "10",
                               *args], capture_output=True, text=True, timeout=120)

    def test_abort_and_estop_interrupt_homing(self):
        self.client.wait_state(MACHINE, {"idle"})
        reply = self.client.request(MACHINE, "home", "Z")
        self.assertTrue(reply.accepted, reply.message)
        self.client.wait_state(MACHINE, {"homing"})
        self.assertTrue(self.client.request(MACHINE, "abort").accepted)
        status = self.client.wait_state(MACHINE, {"idle"})
        self.assertEqual(status.error, "")
        self.assertIn("Z", status.not_homed.split(","))
        self.assertTrue(self.client.request(MACHINE, "home").accepted)
        self.client.wait_state(MACHINE, {"homing"})
        self.assertTrue(self.client.request(MACHINE, "estop").accepted)
        status = self.client.wait_state(MACHINE, {"fault"})
        self.assertEqual(status.error, "e-stop")
        reply = self.client.request(MACHINE, "reset", timeout=20)
        self.assertTrue(reply.accepted, reply.message)
        status = self.client.wait_state(MACHINE, {"idle"})
        self.assertEqual(status.not_homed, "X,Y1,Y2,Z")

    def test_start_waits_for_homing_then_runs(self):
        status = self.client.wait_state(MACHINE, {"idle"})
        self.assertEqual((status.homed, status.not_homed), ("", "X,Y1,Y2,Z"))
        self.assertTrue(self.client.request(MACHINE, "load", "short.ngc", timeout=20).accepted)
        for verb, argument in (("start", ""), ("start", "3"), ("mdi", "G91 G1 X1 F600")):
            reply = self.client.request(MACHINE, verb, argument)
            self.assertFalse(reply.accepted, f"{verb} {argument}")
            self.assertIn("not homed (X,Y1,Y2,Z): home first", reply.message)
        reply = self.client.request(MACHINE, "home", "Q")
        self.assertFalse(reply.accepted)
        self.assertIn("home 'Q': no such axis or joint", reply.message)
        refused = self.ctl("start")
        self.assertNotEqual(refused.returncode, 0)
        self.assertIn("home first", refused.stderr + refused.stdout)

        z = self.ctl("home", "Z")
        self.assertEqual(z.returncode, 0, z.stdout + z.stderr)
        status = self.client.wait_state(MACHINE, {"loaded"})
        self.assertEqual((status.homed, status.not_homed), ("Z", "X,Y1,Y2"))
        self.assertIn("homed          Z  (not homed: X,Y1,Y2)", z.stdout)

        # The rest (Z again, first), each joint at its home, on the side away from its switch.
        every = self.ctl("home")
        self.assertEqual(every.returncode, 0, every.stdout + every.stderr)
        status = self.client.wait_state(MACHINE, {"loaded"})
        self.assertEqual((status.homed, status.not_homed), ("X,Y1,Y2,Z", ""))
        for name, value in zip(JOINTS, status.joints):
            away = value - HOME[name] if name != "Y2" else HOME[name] - value
            self.assertGreaterEqual(away, -1e-3, name)
            self.assertLess(away, 0.05, name)

        started = self.client.request(MACHINE, "start", timeout=20)
        self.assertTrue(started.accepted, started.message)
        status = self.client.wait_state(MACHINE, {"done", "fault"}, timeout=60)
        self.assertEqual(status.state, "done", status.error)
        self.assertAlmostEqual(status.position[0], 20.0, delta=1e-6)


if __name__ == "__main__":
    unittest.main(argv=[__file__] + UNITTEST_ARGV)
