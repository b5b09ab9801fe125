"""A KRL job (.src) on nurbsd-sim (the shipped daemon with simulated drives), driven by the independent DDS client:
a bad program is refused at LOAD with file:line:col, the sample loads, runs to done and ends on its
last PTP's joints."""
import shutil
import subprocess
import tempfile
import unittest
from pathlib import Path

from nurbsd_dds import Client, test_arguments

ARGS, UNITTEST_ARGV = test_arguments()
ROOT = Path(__file__).resolve().parents[2]
MACHINE_FILE = ROOT / "machines" / "kr6r900-can.toml"
SAMPLE = ROOT / "machines" / "samples" / "kr6-sample.src"
MACHINE = "kr6r900-can"
HOME_DEG = [0.0, -90.0, 90.0, 0.0, 45.0, 0.0]  # the sample's `home`, where it ends


class KrlJob(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.root = tempfile.TemporaryDirectory(prefix="nurbsd-krl-")
        programs = Path(cls.root.name) / "programs"
        programs.mkdir()
        shutil.copy(SAMPLE, programs / SAMPLE.name)
        (programs / "bad.src").write_text("DEF bad()\n  $VEL.CP = 0.1\n  $OUT[1] = TRUE\nEND\n")
        (programs / "far.src").write_text("DEF far()\n  PTP {X 2000, Y 0, Z 250, A 0, B 90, C 0}\nEND\n")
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
        assert code == 0, f"nurbsd-sim exit status {code}:\n{log}"

    def test_bad_programs_are_refused_at_their_source(self):
        reply = self.client.request(MACHINE, "load", "bad.src", timeout=20)
        self.assertFalse(reply.accepted)
        self.assertIn("bad.src:3:3: error:", reply.message)
        reply = self.client.request(MACHINE, "load", "far.src", timeout=20)
        self.assertFalse(reply.accepted)
        self.assertIn("far.src:2:3: error: PTP: the robot cannot reach the target", reply.message)

    def test_the_sample_runs_to_done_on_its_last_joints(self):
        reply = self.client.request(MACHINE, "load", SAMPLE.name, timeout=20)
        self.assertTrue(reply.accepted, reply.message)
        self.assertTrue(self.client.request(MACHINE, "start").accepted)
        self.client.wait_state(MACHINE, {"running"})
        status = self.client.wait_state(MACHINE, {"done", "fault", "aborted"}, timeout=60)
        self.assertEqual(status.state, "done", status.error)
        self.assertEqual(status.line, 23)
        self.assertAlmostEqual(status.progress, 1.0, places=6)
        print(f"KRL job done on joints {list(status.joints)} deg, {status.cycles} cycles, {status.overruns} overruns")
        for got, want in zip(status.joints, HOME_DEG):
            self.assertAlmostEqual(got, want, delta=2e-3)  # a count is 1e-3 deg
        self.assertTrue(self.client.request(MACHINE, "reset").accepted)


if __name__ == "__main__":
    unittest.main(argv=[__file__] + UNITTEST_ARGV)
