#!/usr/bin/env python3
"""The README's first screen shows what the main job prints: runs tools/run-job on the main job's machine
and program (what tools/main-job ends in) and checks that every line pasted in README.md's output block
has the same shape as a line the run printed (numbers masked, since times and cycle counts vary), in the
same order. When the job's output changes, this fails until the README shows the new one.

usage: test_readme_main_job.py SOURCE_DIR   (NURBSD_DAEMON, NURBSD_CTL: the built nurbsd-sim, nurbsctl)
"""
import re
import subprocess
import sys
from pathlib import Path


def pasted_output(readme: str) -> list[str]:
    # After the two commands' block closes, the next fenced block is the main job's output.
    lines = readme.split("./tools/test-all", 1)[1].splitlines()
    fences = [i for i, line in enumerate(lines) if line.startswith("```")]
    if len(fences) < 3:
        sys.exit("README.md: no output block after the two commands")
    block = lines[fences[1] + 1:fences[2]]
    return [line for line in block if line.strip() not in ("...", "")]


def shape(line: str) -> str:
    return re.sub(r"[0-9]+(\.[0-9]+)?", "N", re.sub(r"\[[#-]+\]", "[BAR]", line)).strip()


def main():
    source = Path(sys.argv[1])
    expected = pasted_output((source / "README.md").read_text())
    # install-deps' own line comes before the job; run-job is the part whose output is the job's.
    expected = [line for line in expected if not line.startswith("install-deps:")]
    run = subprocess.run([str(source / "tools/run-job"), str(source / "machines/gantry-xyz.toml"),
                          str(source / "machines/samples/sample-mix.ngc")],
                         capture_output=True, text=True, timeout=120)
    printed = [shape(line) for line in (run.stdout + run.stderr).splitlines()]
    if run.returncode != 0:
        sys.exit(f"run-job exited {run.returncode}:\n{run.stdout}{run.stderr}")
    at = 0
    for line in expected:
        want = shape(line)
        while at < len(printed) and printed[at] != want:
            at += 1
        if at == len(printed):
            sys.exit(f"README.md shows a line the main job did not print (in this order):\n  {line}\n"
                     f"the job printed:\n{run.stdout}{run.stderr}")
        at += 1
    print(f"README.md's {len(expected)} output lines match the job's output")


if __name__ == "__main__":
    main()
