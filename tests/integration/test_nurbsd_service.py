"""tools/nurbsd/nurbsd.service as systemd reads it: its own user, only the capabilities the
real-time loop needs, a secured identity, and a stop timeout longer than the daemon's own stop."""
import configparser
import re
import sys
import unittest
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def unit():
    parser = configparser.ConfigParser(strict=False, interpolation=None, delimiters=("=",))
    parser.optionxform = str
    parser.read_string((ROOT / "tools" / "nurbsd" / "nurbsd.service").read_text())
    return parser["Service"]


class ServiceUnit(unittest.TestCase):
    def test_runs_as_its_own_user(self):
        service = unit()
        self.assertEqual(service["User"], "nurbsd")
        self.assertEqual(service["Group"], "nurbsd")

    def test_only_the_real_time_capabilities(self):
        service = unit()
        wanted = {"CAP_SYS_NICE", "CAP_IPC_LOCK"}
        self.assertEqual(set(service["AmbientCapabilities"].split()), wanted)
        self.assertEqual(set(service["CapabilityBoundingSet"].split()), wanted)
        self.assertEqual(service["NoNewPrivileges"], "yes")

    def test_secured_and_never_insecure(self):
        service = unit()
        self.assertIn("--identity ${NURBSD_IDENTITY}", service["ExecStart"])
        self.assertNotIn("--insecure", service["ExecStart"])

    def test_stop_timeout_outlasts_the_daemons_stop(self):
        header = (ROOT / "tools" / "nurbsd" / "MotionJobExecutor.hpp").read_text()
        stop_ms = int(re.search(r"stop_timeout\{(\d+)\}", header).group(1))
        enable_ms = int(re.search(r"enable_timeout\{(\d+)\}", header).group(1))
        self.assertGreater(int(unit()["TimeoutStopSec"]) * 1000, stop_ms + enable_ms)


if __name__ == "__main__":
    unittest.main(verbosity=2)
