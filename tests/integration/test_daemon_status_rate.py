"""Status keeps coming while idle and while running, and on every state change.

The daemon publishes every 40 ms (25 Hz, the contract promises 20 Hz). The rate is taken from the
daemon's own source timestamps and printed; the test asserts only a fifth of it, so a loaded test
machine cannot fail it while a daemon that stops publishing periodically (only on changes, or not
while a job runs) does.
"""
import sys
import time
import unittest

from nurbsd_dds import OneDaemonTestCase, test_arguments

ARGS, UNITTEST_ARGV = test_arguments()


def rate_hz(stamps_ns):
    return (len(stamps_ns) - 1) / ((stamps_ns[-1] - stamps_ns[0]) * 1e-9)


class StatusRate(OneDaemonTestCase):
    ARGS = ARGS
    LINE_MS = 100

    def stamps_over(self, seconds):
        self.client.poll()
        first = len(self.client.status_log)
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            time.sleep(0.05)
            self.client.poll()
        return [t for machine, _, t in self.client.status_log[first:] if machine == "mill"]

    def test_periodic_idle_and_running(self):
        idle = self.stamps_over(2.0)
        self.assertTrue(self.client.request("mill", "load", "square.ngc").accepted)
        self.assertTrue(self.client.request("mill", "start").accepted)
        running = self.stamps_over(1.0)
        print(f"status rate: idle {rate_hz(idle):.1f} Hz over {len(idle)} samples, "
              f"running {rate_hz(running):.1f} Hz over {len(running)} samples")
        self.assertGreaterEqual(rate_hz(idle), 5.0)
        self.assertGreaterEqual(rate_hz(running), 5.0)
        self.assertTrue(self.client.request("mill", "abort").accepted)
        self.client.wait_state("mill", {"aborted"})
        self.assertTrue(self.client.request("mill", "reset").accepted)
        self.client.wait_state("mill", {"idle"})

    def test_every_state_change_is_published(self):
        self.client.poll()
        first = len(self.client.status_log)
        for verb, argument in (("load", "cell/short.ngc"), ("start", ""), ("pause", ""), ("resume", "")):
            self.assertTrue(self.client.request("mill", verb, argument).accepted)
        self.client.wait_state("mill", {"done"})
        self.assertTrue(self.client.request("mill", "reset").accepted)
        self.client.wait_state("mill", {"idle"})
        states = [state for machine, state, _ in self.client.status_log[first:] if machine == "mill"]
        changes = [s for i, s in enumerate(states) if i == 0 or s != states[i - 1]]
        # Pause and resume answered back to back may publish each state only once: every one is there.
        self.assertEqual(changes[changes.index("loaded"):], ["loaded", "running", "paused", "running", "done", "idle"])


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0], *UNITTEST_ARGV])
