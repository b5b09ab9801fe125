"""The logs of the processes a VM scenario starts, shown on the test's output when it fails: they are
written to the VM's /tmp, which goes with the VM."""
from pathlib import Path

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
