"""What the VM scenarios do with the processes they start: the drive simulator at a real-time priority, and
their logs shown on the test's output when a scenario fails (they are written to the VM's /tmp, which goes
with the VM)."""
from pathlib import Path

# Below nurbsd's real-time loop (SCHED_FIFO 80), above everything else. The simulated drives stand for
# hardware with CPUs of their own: at normal priority Python, candump and the daemon's other threads on
# the emulated CPU held them up for a second at a time (their heartbeats 2.5 s apart on vcan0 while
# nurbsd's own kept within 260 ms), which the daemon rightly took for lost drives.
DRIVE_PRIORITY = 70


def as_drives(command):
    """`command` (nurbs-drive-sim and its arguments) run at the drives' real-time priority."""
    return ["chrt", "--fifo", str(DRIVE_PRIORITY), *[str(c) for c in command]]

TAIL_LINES = 150


def show_logs(logs, tail=TAIL_LINES):
    """`logs`: (label, path) pairs; prints the last `tail` lines of each, every line prefixed with its label."""
    for label, path in logs:
        path = Path(path)
        if not path.exists():
            print(f"{label}: no log ({path} was not written)", flush=True)
            continue
        lines = path.read_text(errors="replace").splitlines()
        print(f"---- {label}: the last {min(tail, len(lines))} of {len(lines)} lines of {path}", flush=True)
        for line in lines[-tail:]:
            print(f"{label}: {line}", flush=True)
