"""nurbsd-web in a real browser: Debian's headless Chromium, driven by Selenium, against the
shipped `nurbsd-sim --bus sim`. What the page shows is checked against what an independent DDS
client (the Python Cyclone binding, nurbsd_dds.Client) sees the daemon do: the job controls, and
the operator's verbs (e-stop, jogs by a step and held, MDI, start at a line, enable/disable).

Runs nurbsd-web and the daemon --insecure (NURBSD_INSECURE=1 from CMake): this test is about the
page and its relay, not DDS Security (daemon_security tests that), on a loopback-only domain of
its own.
"""
import argparse
import http.client
import json
import os
import shutil
import signal
import statistics
import subprocess
import sys
import tempfile
import threading
import time
import unittest
from pathlib import Path

from selenium import webdriver
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.action_chains import ActionChains
from selenium.webdriver.common.by import By
from selenium.webdriver.common.keys import Keys
from selenium.webdriver.support.ui import Select, WebDriverWait

sys.path.insert(0, str(Path(__file__).parent))
import nurbsd_dds  # noqa: E402  (sets this process's discovery tag before any participant)

ARGS = None
MACHINE = "gantry-xyz"
STATES = nurbsd_dds.ALL_STATES | {"jogging", "mdi"}


def parse_arguments():
    parser = argparse.ArgumentParser()
    parser.add_argument("--nurbsd", required=True, help="nurbsd-sim: the daemon with simulated drives")
    parser.add_argument("--web", required=True)
    parser.add_argument("--source", required=True, help="the repository")
    parser.add_argument("--artifacts", required=True, help="where screenshots go")
    parser.add_argument("--domain", type=int, required=True)
    return parser.parse_known_args()


def chromium():
    options = webdriver.ChromeOptions()
    options.binary_location = "/usr/bin/chromium"
    profile = tempfile.mkdtemp(prefix="nurbsd-web-chromium-")
    for flag in ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync",
                 "--disable-dev-shm-usage", "--window-size=1400,900", f"--user-data-dir={profile}"):
        options.add_argument(flag)
    driver = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=options)
    driver.profile = profile
    return driver


def close(driver):
    driver.quit()
    shutil.rmtree(driver.profile, ignore_errors=True)


class Processes:
    """nurbsd and nurbsd-web over one program directory, on the test's domain."""

    def __init__(self, root):
        self.root = Path(root)
        self.programs = self.root / "programs"
        self.programs.mkdir()
        shutil.copy(Path(ARGS.source) / "machines/samples/sample-mix.ngc", self.programs)
        (self.root / "secret.ngc").write_text("G1 Z-500\n")
        # The gantry as shipped, but for a heartbeat of 500 ms instead of 100: its drives are simulated
        # by threads of the daemon, which starve for >150 ms while Chromium starts on a loaded 2-core
        # machine, and a lost heartbeat (rightly) faults the machine; that is not what this test is about.
        shipped = (Path(ARGS.source) / "machines/gantry-xyz.toml").read_text()
        assert "heartbeat_ms = 100" in shipped
        self.machine_file = self.root / "gantry-xyz.toml"
        # Likewise the following error window (1 mm as shipped): starved simulated drives lag behind;
        # and the TPDO timeout (20 ms as shipped): at a load average of 14 their TPDOs paused for 21 cycles.
        assert "following_error_window = 1000 " in shipped
        assert "tpdo_timeout_ms = 20 " in shipped
        self.machine_file.write_text(shipped.replace("heartbeat_ms = 100", "heartbeat_ms = 500")
                                     .replace("following_error_window = 1000 ", "following_error_window = 20000 ")
                                     .replace("tpdo_timeout_ms = 20 ", "tpdo_timeout_ms = 500 "))
        self.daemon = None
        self.start_daemon()
        self.web_log = open(self.root / "web.log", "w+b")
        self.web = subprocess.Popen(
            [ARGS.web, "--port", "0", "--insecure", "--programs", str(self.programs), "--machine-file",
             str(self.machine_file), "--domain", str(ARGS.domain)],
            stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
        self.web_stdout = None
        line = ""
        while "serving http://" not in line:  # its log goes to stdout too
            line = self.web.stdout.readline().decode()
            self.web_log.write(line.encode())
            if not line:
                self.stop()
                raise AssertionError(f"nurbsd-web did not start: {self.web_log_text()}")
        self.url = line.split("serving ")[1].split()[0]
        # Its log lines follow on stdout: into the log file (a pipe nobody reads would stall it).
        self.web_stdout = threading.Thread(target=self.copy_web_stdout, daemon=True)
        self.web_stdout.start()
        self.host, self.port = self.url[len("http://"):].rstrip("/").rsplit(":", 1)

    def start_daemon(self):
        def before_start():  # ahead of Chromium on the CPU where the user may (root); as is elsewhere
            try:
                os.nice(-10)
            except PermissionError:
                pass
        with open(self.root / "nurbsd.log", "ab") as log:
            self.daemon = subprocess.Popen(preexec_fn=before_start, args=
                [ARGS.nurbsd, "--machine", str(self.machine_file), "--bus", "sim", "--programs", str(self.programs),
                 "--domain", str(ARGS.domain)], stdout=log, stderr=subprocess.STDOUT)

    def stop_daemon(self):
        self.daemon.send_signal(signal.SIGTERM)
        return self.daemon.wait(20)

    def copy_web_stdout(self):
        for line in iter(self.web.stdout.readline, b""):
            self.web_log.write(line)

    def web_log_text(self):
        self.web_log.flush()
        return (self.root / "web.log").read_text(errors="replace")

    def stop(self):
        self.web.send_signal(signal.SIGTERM)
        web_code = self.web.wait(20)
        if self.web_stdout:
            self.web_stdout.join(10)
        self.web.stdout.close()
        self.web_log.close()
        daemon_code = self.stop_daemon() if self.daemon.poll() is None else self.daemon.returncode
        return web_code, daemon_code


class WebPendantTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory(prefix="nurbsd-web-test-")
        cls.procs = Processes(cls.tmp.name)
        cls.dds = nurbsd_dds.Client(ARGS.domain, name="web-test-observer")
        cls.dds.wait_for([MACHINE], timeout=60)
        cls.artifacts = Path(ARGS.artifacts)
        cls.artifacts.mkdir(parents=True, exist_ok=True)

    @classmethod
    def tearDownClass(cls):
        web_code, daemon_code = cls.procs.stop()
        for log in ("nurbsd.log", "web.log"):  # kept with the screenshots, for whoever reads a failure
            shutil.copy(Path(cls.tmp.name) / log, cls.artifacts / log)
        cls.tmp.cleanup()
        assert web_code == 0, f"nurbsd-web exit status {web_code}"
        assert daemon_code == 0, f"nurbsd exit status {daemon_code}"

    def setUp(self):
        state = self.dds.wait_state(MACHINE, STATES, timeout=30).state
        if state in ("running", "paused", "jogging", "mdi"):
            self.dds.request(MACHINE, "abort")
            state = self.dds.wait_state(MACHINE, {"aborted", "done", "fault"}, timeout=30).state
        if state != "idle":
            self.assertTrue(self.dds.request(MACHINE, "reset").accepted)
        self.dds.wait_state(MACHINE, {"idle"})
        self.assertTrue(self.dds.request(MACHINE, "override", "1.0").accepted)

    # -- helpers -----------------------------------------------------------------------------
    def open_page(self):
        driver = chromium()
        self.addCleanup(close, driver)
        driver.get(self.procs.url)
        wait = WebDriverWait(driver, 30, poll_frequency=0.05)
        wait.until(lambda d: any(o.get_attribute("value") == MACHINE
                                 for o in d.find_elements(By.CSS_SELECTOR, "#machine-select option")))
        Select(driver.find_element(By.ID, "machine-select")).select_by_value(MACHINE)
        return driver, wait

    def text(self, driver, element_id):
        return driver.find_element(By.ID, element_id).text

    def current_line(self, driver):
        lines = driver.find_elements(By.CSS_SELECTOR, "#program-text .ln.current")
        return int(lines[0].get_attribute("data-line")) if lines else None

    def dds_status(self):
        # poll() takes at most 1000 samples (40 s at 25 Hz): take the whole backlog, to the newest.
        while True:
            before = len(self.dds.status_log)
            self.dds.poll()
            if len(self.dds.status_log) - before < 1000:
                return self.dds.latest[MACHINE]

    def wait_dds(self, predicate, what, timeout=20.0):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            status = self.dds_status()
            if predicate(status):
                return status
            time.sleep(0.02)
        self.fail(f"daemon did not {what} within {timeout} s (state {self.dds_status().state})")

    def click(self, driver, button):
        driver.find_element(By.ID, f"btn-{button}").click()

    def load_and_start(self, driver, wait):
        wait.until(lambda d: "sample-mix.ngc" in [o.get_attribute("value") for o in
                                                  d.find_elements(By.CSS_SELECTOR, "#program-select option")])
        Select(driver.find_element(By.ID, "program-select")).select_by_value("sample-mix.ngc")
        self.click(driver, "load")
        self.wait_dds(lambda s: s.state == "loaded", "load the program")
        wait.until(lambda d: self.text(d, "state") == "loaded")
        # The dry run's toolpath arrives with the program text.
        wait.until(lambda d: "mm planned" in self.text(d, "preview-info"))
        wait.until(lambda d: len(d.find_elements(By.CSS_SELECTOR, "#program-text .ln")) == 22)
        # Slow the job (before it starts: a loaded machine may take seconds per browser step) so that
        # every step of the test sees it running.
        slider = driver.find_element(By.ID, "override-slider")
        wait.until(lambda d: slider.get_attribute("value") == "100")  # the daemon's override, shown
        driver.execute_script("arguments[0].focus()", slider)
        # Keys, as an operator's: page down is a tenth of the range (20 %), an arrow one step (5 %).
        slider.send_keys(Keys.PAGE_DOWN, Keys.PAGE_DOWN, Keys.PAGE_DOWN, Keys.PAGE_DOWN, Keys.ARROW_LEFT, Keys.ARROW_LEFT)
        # The override slider moves the daemon's feed override (seen on DDS, not on the page).
        self.wait_dds(lambda s: abs(s.feed_override - 0.10) < 1e-9, "follow the slider to 10 %")
        self.click(driver, "start")
        self.wait_dds(lambda s: s.state == "running", "start")
        return slider

    # -- tests -------------------------------------------------------------------------------
    def test_job_from_the_browser(self):
        driver, wait = self.open_page()
        self.load_and_start(driver, wait)
        wait.until(lambda d: self.text(d, "override-value") == "10")

        # The position readout follows the machine.
        wait.until(lambda d: self.text(d, "state") == "running")
        first = [self.text(driver, f"pos-p{a}") for a in "xyz"]
        wait.until(lambda d: [self.text(d, f"pos-p{a}") for a in "xyz"] != first)
        # The daemon's program coordinates, and machine ones from the dry run's work offset (G54 here).
        # The page's reading lies between the daemon's just before and just after it (each Selenium
        # round trip takes a while on a loaded machine, so one script reads all six at once).
        before = list(self.dds_status().position)
        shown, machine = driver.execute_script(
            "const read = (kind) => ['x', 'y', 'z'].map(a => parseFloat(document.getElementById(`pos-${kind}${a}`).textContent));"
            "return [read('p'), read('m')];")
        after = list(self.dds_status().position)
        for axis, (s, b, a) in enumerate(zip(shown, before, after)):
            # 2 mm: the display's rounding and the page's few ms behind the observer, at up to 250 mm/s.
            self.assertTrue(min(b, a) - 2.0 <= s <= max(b, a) + 2.0,
                            f"axis {'xyz'[axis]}: page {shown}, daemon before {before}, after {after}")
        self.assertNotEqual(machine, shown)
        # The highlight is on the daemon's line, and moves.
        line = wait.until(lambda d: self.current_line(d))
        self.assertGreater(line, 1)
        wait.until(lambda d: (self.current_line(d) or 0) > line)
        dds_line = self.dds_status().line
        self.assertLessEqual(abs(dds_line - self.current_line(driver)), 1)
        time.sleep(1.0)  # some path run, some feed plotted
        driver.save_screenshot(str(self.artifacts / "web-pendant-running.png"))

        # Status reaches the page at the rate it leaves the daemon, unpolled.
        t0 = time.monotonic()
        self.dds.poll()
        dds_before = len(self.dds.status_log)
        page_before = driver.execute_script("return window.nurbsdMetrics.events")
        time.sleep(2.0)
        self.dds.poll()
        dds_rate = (len(self.dds.status_log) - dds_before) / (time.monotonic() - t0)
        page_rate = (driver.execute_script("return window.nurbsdMetrics.events") - page_before) / 2.0
        latencies = driver.execute_script("return window.nurbsdMetrics.latencies.slice(-50)")
        print(f"status: daemon {dds_rate:.1f}/s on DDS, page {page_rate:.1f}/s; nurbsd-web to page latency "
              f"p50 {statistics.median(latencies):.1f} ms, max {max(latencies):.1f} ms", file=sys.stderr)
        self.assertGreater(page_rate, 0.8 * dds_rate)

        # Pause and resume, then abort, each seen by the daemon.
        self.click(driver, "pause")
        self.wait_dds(lambda s: s.state == "paused", "pause")
        wait.until(lambda d: self.text(d, "state") == "paused")
        self.click(driver, "resume")
        self.wait_dds(lambda s: s.state == "running", "resume")
        self.click(driver, "abort")
        self.wait_dds(lambda s: s.state == "aborted", "abort")
        wait.until(lambda d: self.text(d, "state") == "aborted")

    def test_two_browsers(self):
        first, first_wait = self.open_page()
        second, second_wait = self.open_page()
        self.load_and_start(first, first_wait)
        # The second browser sees the job the first one started, and both follow it.
        for driver, wait in ((first, first_wait), (second, second_wait)):
            wait.until(lambda d: self.text(d, "state") == "running")
            wait.until(lambda d: self.current_line(d) is not None)
        before = self.text(second, "pos-px")
        second_wait.until(lambda d: self.text(d, "pos-px") != before)
        time.sleep(1.0)
        first.save_screenshot(str(self.artifacts / "web-pendant-browser-1.png"))
        second.save_screenshot(str(self.artifacts / "web-pendant-browser-2.png"))
        # A command from the second browser acts on the job the first started.
        self.click(second, "pause")
        self.wait_dds(lambda s: s.state == "paused", "pause from the second browser")
        first_wait.until(lambda d: self.text(d, "state") == "paused")
        self.click(first, "abort")
        self.wait_dds(lambda s: s.state == "aborted", "abort from the first browser")
        second_wait.until(lambda d: self.text(d, "state") == "aborted")

    def page_position(self, driver):
        return driver.execute_script(
            "return ['x', 'y', 'z'].map(a => parseFloat(document.getElementById(`pos-p${a}`).textContent));")

    def assert_page_shows(self, driver, wait, position):
        """The page's program readout (3 decimals) comes to `position`."""
        def shown(d):
            page = self.page_position(d)
            return all(abs(p - q) <= 0.0006 for p, q in zip(page, position))
        wait.until(shown, f"page position {self.page_position(driver)}, daemon {list(position)}")

    def wait_at_rest(self, predicate, what, timeout=30.0):
        return self.wait_dds(lambda s: s.state == "idle" and predicate(s), what, timeout)

    def test_estop_while_running(self):
        driver, wait = self.open_page()
        self.load_and_start(driver, wait)
        wait.until(lambda d: self.text(d, "state") == "running")
        moving = list(self.dds_status().position)
        self.wait_dds(lambda s: list(s.position) != moving, "move")
        # The red button: in view wherever the page is scrolled, and much the largest control.
        driver.execute_script("window.scrollTo(0, document.body.scrollHeight)")
        top, bottom, area, inner, largest_other = driver.execute_script(
            "const box = b => b.getBoundingClientRect(); const r = box(document.getElementById('btn-estop'));"
            "const others = [...document.querySelectorAll('button:not(#btn-estop)')].map(b => box(b).width * box(b).height);"
            "return [r.top, r.bottom, r.width * r.height, innerHeight, Math.max(...others)];")
        self.assertGreaterEqual(top, 0)
        self.assertLessEqual(bottom, inner)
        self.assertGreater(area, 3 * largest_other)
        pressed = time.monotonic()
        self.click(driver, "estop")
        status = self.wait_dds(lambda s: s.state == "fault", "latch the e-stop fault", timeout=10)
        faulted_ms = 1000 * (time.monotonic() - pressed)
        self.assertEqual(status.error, "e-stop")
        wait.until(lambda d: d.execute_script("return window.nurbsdMetrics.estopReplyMs") is not None)
        print(f"e-stop: the page's press to the daemon's reply "
              f"{driver.execute_script('return window.nurbsdMetrics.estopReplyMs'):.1f} ms; Selenium's click to the "
              f"fault status on DDS {faulted_ms:.0f} ms", file=sys.stderr)
        wait.until(lambda d: self.text(d, "state") == "fault")
        wait.until(lambda d: self.text(d, "error") == "e-stop")
        wait.until(lambda d: "estop: e-stop" in self.text(d, "reply"))
        # A quick stop, not a path: the position stops changing (the simulated drives' ramp takes ms).
        time.sleep(0.3)
        stopped = list(self.dds_status().position)
        time.sleep(1.0)
        self.assertEqual(list(self.dds_status().position), stopped)
        self.assert_page_shows(driver, wait, stopped)
        # Latched: start is refused until reset, with the daemon's reason on the page.
        self.click(driver, "start")
        wait.until(lambda d: "start refused" in self.text(d, "reply") and "reset first" in self.text(d, "reply"))
        self.assertEqual(self.dds_status().state, "fault")
        driver.save_screenshot(str(self.artifacts / "web-pendant-estop.png"))
        self.click(driver, "reset")
        self.wait_dds(lambda s: s.state == "idle", "reset after the e-stop")
        wait.until(lambda d: self.text(d, "state") == "idle")
        self.assertEqual(list(self.dds_status().position), stopped)

    def test_step_jogs_and_mdi(self):
        driver, wait = self.open_page()
        wait.until(lambda d: self.text(d, "state") == "idle")
        wait.until(lambda d: d.find_elements(By.ID, "jog-X-plus"))
        self.assertEqual(driver.find_elements(By.ID, "jog-A1-plus"), [], "a gantry jogs X, Y, Z only")
        Select(driver.find_element(By.ID, "jog-step")).select_by_visible_text("10")
        speed = driver.find_element(By.ID, "jog-speed")
        speed.clear()
        speed.send_keys("50")
        # A step moves the readout by the step, exactly (the daemon's target is the step).
        x0, y0, z0 = self.dds_status().position
        driver.find_element(By.ID, "jog-X-plus").click()
        at = self.wait_at_rest(lambda s: abs(s.position[0] - (x0 + 10)) < 1e-6, "jog X by +10")
        self.assertAlmostEqual(at.position[1], y0, delta=1e-9)
        self.assert_page_shows(driver, wait, at.position)
        Select(driver.find_element(By.ID, "jog-step")).select_by_visible_text("1")
        driver.find_element(By.ID, "jog-Z-minus").click()
        at = self.wait_at_rest(lambda s: abs(s.position[2] - (z0 - 1)) < 1e-6, "jog Z by -1")
        self.assert_page_shows(driver, wait, at.position)
        wait.until(lambda d: "jog Z 50 -1: now jogging" in self.text(d, "reply"))

        # MDI: a rapid to X12 by the observer first (the sample's path may have left X far away), then
        # the page's block at F600.
        self.assertTrue(self.dds.request(MACHINE, "mdi", "G90 G0 X12").accepted)
        self.wait_at_rest(lambda s: abs(s.position[0] - 12) < 1e-6, "rapid to X12")
        mdi = driver.find_element(By.ID, "mdi-text")
        mdi.clear()
        mdi.send_keys("G1 X10 F600")
        self.click(driver, "mdi")
        at = self.wait_at_rest(lambda s: abs(s.position[0] - 10) < 1e-6, "run the MDI block to X10")
        self.assert_page_shows(driver, wait, at.position)
        wait.until(lambda d: "mdi G1 X10 F600: now mdi" in self.text(d, "reply"))
        # A bad line among good ones: the daemon's error, with its line and column, on the page; nothing moves.
        mdi.clear()
        mdi.send_keys("G1 X20 F600\nG1 X30 Q5")  # Enter makes a new line; Ctrl+Enter would run it
        self.assertEqual(mdi.get_attribute("value"), "G1 X20 F600\nG1 X30 Q5")
        self.click(driver, "mdi")
        wait.until(lambda d: "refused" in self.text(d, "reply"))
        reply = self.text(driver, "reply")
        self.assertIn("mdi G1 X20 F600 | G1 X30 Q5 refused", reply)
        self.assertIn("mdi:2:8:", reply)
        self.assertIn("Q5", reply)
        self.assertEqual(driver.find_element(By.ID, "reply").get_attribute("class"), "reply refused")
        driver.save_screenshot(str(self.artifacts / "web-pendant-mdi-error.png"))
        time.sleep(0.3)
        self.assertEqual(list(self.dds_status().position), list(at.position))
        self.assertEqual(self.dds_status().state, "idle")

    def test_held_jog_and_its_dead_man(self):
        driver, wait = self.open_page()
        wait.until(lambda d: self.text(d, "state") == "idle")
        wait.until(lambda d: d.find_elements(By.ID, "jog-Y-plus"))
        driver.find_element(By.ID, "jog-mode-hold").click()
        speed = driver.find_element(By.ID, "jog-speed")
        speed.clear()
        speed.send_keys("20")
        # Toward the middle of the travel, so that no soft limit ends the jog.
        y0 = self.dds_status().position[1]
        button = "jog-Y-plus" if y0 < 0 else "jog-Y-minus"
        sign = 1 if y0 < 0 else -1
        ActionChains(driver).click_and_hold(driver.find_element(By.ID, button)).perform()
        self.wait_dds(lambda s: s.state == "jogging", "jog while the button is held", timeout=10)
        # Held far longer than the daemon's 120 ms dead-man and the pendant's 400 ms lease: still jogging.
        time.sleep(1.0)
        self.assertEqual(self.dds_status().state, "jogging")
        driver.save_screenshot(str(self.artifacts / "web-pendant-jogging.png"))
        ActionChains(driver).release().perform()
        released = time.monotonic()
        print(f"held jog: longest gap between the page's renewals {driver.execute_script('return window.nurbsdMetrics.renewGapMaxMs')} ms",
              file=sys.stderr)
        at = self.wait_at_rest(lambda s: True, "stop the jog when the button is let go", timeout=10)
        self.assertLess(time.monotonic() - released, 3.0)
        moved = sign * (at.position[1] - y0)
        self.assertGreater(moved, 20 * 0.8, "moved for as long as it was held")
        wait.until(lambda d: "(held)" in self.text(d, "reply"))

        # A page that hangs while the button is held (its script busy for 4 s: no renewal, no release
        # ever sent): the pendant's lease lapses and the jog stops, with the button still down.
        y1 = at.position[1]
        ActionChains(driver).click_and_hold(driver.find_element(By.ID, button)).perform()
        self.wait_dds(lambda s: s.state == "jogging", "jog again", timeout=10)
        driver.execute_script("setTimeout(() => { const t = Date.now() + 4000; while (Date.now() < t); }, 0)")
        hung = time.monotonic()
        self.wait_at_rest(lambda s: True, "stop the jog of a hung page", timeout=10)
        self.assertLess(time.monotonic() - hung, 3.0)
        self.assertIn("hold lapsed", self.procs.web_log_text())
        self.assertNotEqual(self.dds_status().position[1], y1)
        # Awake again with the button still down, the page is told the hold ended; it does not restart.
        wait.until(lambda d: "the hold lapsed" in self.text(d, "reply"))
        ActionChains(driver).release().perform()
        self.assertEqual(self.dds_status().state, "idle")

    def test_start_at_line_and_drives(self):
        driver, wait = self.open_page()
        wait.until(lambda d: self.text(d, "state") == "idle")
        for verb in ("enable", "disable"):
            self.click(driver, verb)
            wait.until(lambda d: self.text(d, "reply").startswith(f"{verb}: "))
        wait.until(lambda d: "sample-mix.ngc" in [o.get_attribute("value") for o in
                                                  d.find_elements(By.CSS_SELECTOR, "#program-select option")])
        Select(driver.find_element(By.ID, "program-select")).select_by_value("sample-mix.ngc")
        self.click(driver, "load")
        self.wait_dds(lambda s: s.state == "loaded", "load the program")
        wait.until(lambda d: len(d.find_elements(By.CSS_SELECTOR, "#program-text .ln")) == 22)
        # A click on line 17 of the program picks it; Check shows the daemon's plan and moves nothing.
        driver.find_element(By.CSS_SELECTOR, '#program-text .ln[data-line="17"]').click()
        self.assertEqual(driver.find_element(By.ID, "start-line").get_attribute("value"), "17")
        before = list(self.dds_status().position)
        self.click(driver, "start-check")
        wait.until(lambda d: "line 17: approach" in self.text(d, "reply"))
        self.assertEqual(self.dds_status().state, "loaded")
        self.assertEqual(list(self.dds_status().position), before)
        # Start there: the approach (its own few lines), then lines 17 on; none of 7-16 (the NURBS) run.
        self.click(driver, "start-line")
        lines = set()
        def ended(s):
            lines.add(s.line)
            return s.state == "done"
        self.wait_dds(ended, "run from line 17 to the end", timeout=60)
        self.assertFalse(lines & set(range(7, 17)), sorted(lines))
        self.assertIn(21, lines)
        wait.until(lambda d: self.text(d, "state") == "done")

    def test_home_optional_stop_and_spindle_override(self):
        driver, wait = self.open_page()
        wait.until(lambda d: self.text(d, "state") == "idle")
        before = list(self.dds_status().position)
        # The optional-stop switch follows the daemon's, and a click turns the daemon's off and on.
        switch = driver.find_element(By.ID, "optional-stop")
        self.assertTrue(self.dds_status().optional_stop)
        wait.until(lambda d: switch.is_selected())
        switch.click()
        self.wait_dds(lambda s: not s.optional_stop, "turn the optional stop off")
        wait.until(lambda d: self.text(d, "reply") == "optional-stop off: optional stop off (M1 goes on)")
        self.assertFalse(switch.is_selected())
        switch.click()
        self.wait_dds(lambda s: s.optional_stop, "turn the optional stop on again")
        # The spindle override slider: keys as an operator's, an arrow one step (5 %).
        slider = driver.find_element(By.ID, "spindle-slider")
        wait.until(lambda d: slider.get_attribute("value") == "100")
        driver.execute_script("arguments[0].focus()", slider)
        slider.send_keys(*[Keys.ARROW_LEFT] * 4)
        self.wait_dds(lambda s: abs(s.spindle_override - 0.80) < 1e-9, "follow the spindle slider to 80 %")
        wait.until(lambda d: self.text(d, "spindle-slider-value") == "80 %")
        slider.send_keys(*[Keys.ARROW_RIGHT] * 4)
        self.wait_dds(lambda s: abs(s.spindle_override - 1.0) < 1e-9, "follow the spindle slider back to 100 %")
        # Home: the gantry's drives run their homing methods (limit switches, Z first); the page shows
        # every joint homed, as the daemon's status says.
        self.assertEqual(self.text(driver, "homed"), "not " + self.dds_status().not_homed)
        self.click(driver, "home")
        self.wait_dds(lambda s: s.state == "homing", "start homing")
        status = self.wait_dds(lambda s: s.state == "idle" and not s.not_homed, "home every joint", timeout=90)
        self.assertEqual(status.error, "")
        wait.until(lambda d: self.text(d, "homed") == status.homed)
        self.assertIn("Z", status.homed.split(","))
        driver.save_screenshot(str(self.artifacts / "pendant-homed.png"))
        # Back where it stood (homing leaves X and Y at their switches, by the soft limits), for the
        # tests after this one: across at the top, then down.
        x, y, z = before
        reply = self.dds.request(MACHINE, "mdi", f"G21 G90 G54 G49 G0 X{x:.4f} Y{y:.4f} | G0 Z{z:.4f}")
        self.assertTrue(reply.accepted, reply.message)
        self.wait_dds(lambda s: s.state == "idle" and max(abs(a - b) for a, b in zip(s.position, before)) < 1e-3,
                      "go back where it stood", timeout=60)

    def test_daemon_restart(self):
        driver, wait = self.open_page()
        wait.until(lambda d: self.text(d, "state") == "idle")
        self.assertEqual(self.procs.stop_daemon(), 0)
        wait.until(lambda d: self.text(d, "state") == "no daemon")
        self.procs.start_daemon()
        WebDriverWait(driver, 60, poll_frequency=0.05).until(lambda d: self.text(d, "state") == "idle")
        self.dds.wait_for([MACHINE], timeout=60)
        # Commands reach the new daemon.
        Select(driver.find_element(By.ID, "program-select")).select_by_value("sample-mix.ngc")
        self.click(driver, "load")
        self.wait_dds(lambda s: s.state == "loaded", "load through the pendant after the restart", timeout=30)

    def request(self, method, path, body=None, headers=None):
        connection = http.client.HTTPConnection(self.procs.host, int(self.procs.port), timeout=30)
        h = {"Host": f"{self.procs.host}:{self.procs.port}", "Content-Type": "application/json"}
        h.update(headers or {})
        connection.request(method, path, body=body, headers=h)
        response = connection.getresponse()
        data = response.read()
        connection.close()
        return response.status, json.loads(data) if data else {}

    def command(self, body, headers=None):
        return self.request("POST", "/api/command", body=body, headers=headers)

    def test_bad_input_is_refused_with_the_reason(self):
        before = list(self.dds_status().position)
        cases = [
            (self.command(json.dumps({"machine": MACHINE, "verb": "selfdestruct"})), 400, "unknown verb 'selfdestruct'"),
            (self.command('{"machine": "gantry-xyz", "verb": '), 400, "malformed JSON"),
            (self.command('[1, 2, 3]'), 400, "expected a JSON object"),
            (self.command(json.dumps({"machine": MACHINE, "verb": 7})), 400, "'verb' must be a string"),
            (self.command(json.dumps({"machine": MACHINE, "verb": "load", "argument": "x" * 5000})), 413,
             "at most 4096"),
            (self.command(json.dumps({"machine": MACHINE, "verb": "override", "argument": "y" * 2000})), 400,
             "at most 1024"),
            (self.command(json.dumps({"machine": MACHINE, "verb": "load", "argument": "../secret.ngc"})), 400,
             ".."),
            (self.command(json.dumps({"machine": MACHINE, "verb": "load", "argument": "/etc/passwd"})), 400,
             "absolute"),
            (self.request("GET", "/api/program?name=..%2Fsecret.ngc"), 400, ".."),
            (self.request("GET", "/api/preview?name=%2Fetc%2Fpasswd"), 400, "absolute"),
            (self.request("GET", "/api/program?name=%zz"), 400, "malformed query"),
            (self.command(json.dumps({"machine": MACHINE, "verb": "override", "argument": "banana"})), 409, ""),
            (self.command(json.dumps({"machine": "no-such-machine", "verb": "start"})), 503, "no nurbsd"),
            (self.command(json.dumps({"machine": MACHINE, "verb": "start"}), {"Origin": "http://evil.example"}),
             403, "origin"),
            (self.command(json.dumps({"machine": MACHINE, "verb": "start"}), {"Content-Type": "text/plain"}),
             415, "application/json"),
            (self.command(json.dumps({"machine": MACHINE, "verb": "start"}), {"Host": "evil.example:80"}),
             421, "not this pendant"),
            (self.request("GET", "/../../etc/passwd"), 404, "no file"),
            (self.request("GET", "/api/command"), 405, "POST only"),
            # The operator's verbs: jogs and MDI whose shape is wrong never reach the daemon.
            (self.command(json.dumps({"machine": MACHINE, "verb": "jog", "argument": "X 20"})), 400, "dead-man"),
            (self.command(json.dumps({"machine": MACHINE, "verb": "jog", "argument": "X nan 1"})), 400, "finite"),
            (self.command(json.dumps({"machine": MACHINE, "verb": "jog", "argument": "X"})), 400,
             "expected [base|tool] AXIS SPEED [DISTANCE]"),
            (self.command(json.dumps({"machine": MACHINE, "verb": "jog", "argument": "X 1 " + "0" * 1100 + "1"})),
             400, "at most 1024"),
            (self.command(json.dumps({"machine": MACHINE, "verb": "mdi", "argument": " \n  \n"})), 400, "no line"),
            (self.command(json.dumps({"machine": MACHINE, "verb": "mdi", "argument": "G1 X1\nG1 \u0001X2"})), 400,
             "mdi:2:4: control character"),
            (self.command(json.dumps({"machine": MACHINE, "verb": "mdi", "argument": "G4 P0\n" * 200})), 400,
             "at most 1024"),
            (self.request("POST", "/api/jog", json.dumps({"machine": MACHINE, "argument": "X 20", "hold": "grab"})),
             400, "press, renew or release"),
            (self.request("POST", "/api/jog", json.dumps({"machine": MACHINE, "argument": "X 20 5", "hold": "press"})),
             400, "a jog by a distance"),
            (self.request("POST", "/api/jog", json.dumps({"machine": MACHINE, "argument": "X 20", "hold": "renew"})),
             409, "not held"),
            (self.request("POST", "/api/jog", json.dumps({"machine": MACHINE, "hold": 1})), 400, "'hold' must be a string"),
            # ... and what only the daemon can judge comes back with its reason.
            (self.command(json.dumps({"machine": MACHINE, "verb": "jog", "argument": "Q 10 1"})), 409, "unknown axis 'Q'"),
            (self.command(json.dumps({"machine": MACHINE, "verb": "jog", "argument": "X 10 1000"})), 409, "soft limit"),
            (self.request("POST", "/api/jog", json.dumps({"machine": MACHINE, "argument": "Q 20", "hold": "press"})),
             409, "unknown axis 'Q'"),
            (self.command(json.dumps({"machine": MACHINE, "verb": "mdi", "argument": "G1 X10 F600\nG1 X20 Q5"})), 409,
             "mdi:2:8:"),
            (self.command(json.dumps({"machine": MACHINE, "verb": "estop", "argument": "now"})), 409, "takes no argument"),
            # Home, the optional stop and the spindle override: their shape is checked before the daemon ...
            (self.command(json.dumps({"machine": MACHINE, "verb": "home", "argument": "X;rm -rf"})), 400,
             "not an axis or joint name"),
            (self.command(json.dumps({"machine": MACHINE, "verb": "optional-stop", "argument": "maybe"})), 400,
             "takes on or off"),
            (self.command(json.dumps({"machine": MACHINE, "verb": "spindle-override", "argument": "200"})), 400,
             "outside 50 to 120 %"),
            (self.command(json.dumps({"machine": MACHINE, "verb": "spindle-override", "argument": "lots"})), 400,
             "is not a number"),
            # ... which axes a machine has, the daemon.
            (self.command(json.dumps({"machine": MACHINE, "verb": "home", "argument": "Q"})), 409,
             "no such axis or joint"),
            (self.command(json.dumps({"machine": MACHINE, "verb": "start", "argument": "seventeen"})), 409,
             "expected a line number"),
        ]
        for (status, body), want_status, want_reason in cases:
            with self.subTest(want_reason or want_status):
                self.assertEqual(status, want_status, body)
                reason = body.get("error", body.get("message", ""))
                self.assertIn(want_reason.lower(), reason.lower(), body)
        # The daemon refused the bad override itself, with its reason.
        status, body = self.command(json.dumps({"machine": MACHINE, "verb": "override", "argument": "banana"}))
        self.assertFalse(body["accepted"])
        self.assertTrue(body["message"])
        # Unharmed: the daemon is idle, answers, and took none of these (nothing moved).
        self.assertEqual(self.dds_status().state, "idle")
        self.assertEqual(list(self.dds_status().position), before)
        self.assertTrue(self.dds.request(MACHINE, "load", "sample-mix.ngc").accepted)
        status, body = self.command(json.dumps({"machine": MACHINE, "verb": "reset"}))
        self.assertEqual((status, body["accepted"]), (200, True), body)
        self.assertEqual(self.procs.web.poll(), None, "nurbsd-web still runs")


if __name__ == "__main__":
    ARGS, rest = parse_arguments()
    unittest.main(argv=[sys.argv[0], *rest], verbosity=2)
