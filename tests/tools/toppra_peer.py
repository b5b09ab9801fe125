"""nurbsd's robot plans against TOPP-RA (toppra, PyPI): the time-optimal parameterisation of the same joint path.

  toppra_peer.py NURBS_PLAN MACHINE_TOML PROGRAM [--from-line N] [--max-ratio R] [--with TOML] [nurbs-plan options...]

--with appends TOML tables to (a copy of) the machine file: the UR5's ships without [cycle] and [path];
--edit "FROM|TO" replaces text in that copy (e.g. the KR6's orientation mode).

Runs nurbs-plan --csv on PROGRAM, takes the joint path q(s) it commanded (s the tool point's arc length from
the setpoints, cut where nurbsd comes to rest; from program line N on, so that a PTP before the path is left out), and asks TOPP-RA for the fastest traversal of that path within the same
joint speed limits (the URDF's) and accelerations (the machine file's), the path speed V and the path
acceleration A (a seventh coordinate q7 = s with V and A as its limits); then again with nurbsd's normal
acceleration bound on curves as well (v <= sqrt(A / k), k from the setpoints' path). Prints one line:
  nurbsd_s toppra_s ratio joint_speed_ratio joint_accel_ratio toppra_curved_s ratio_curved
joint_*_ratio the worst |difference| / T (and T^2) of nurbsd's joints over their limits. Exits 1 when
ratio_curved exceeds R, or a joint its speed or acceleration (beyond the CSV's 1e-9 deg rounding).
"""
import math
import subprocess
import sys
import tempfile
import tomllib
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import toppra as ta
import toppra.algorithm as algo
import toppra.constraint as constraint


def machine_limits(toml_path, extra):
    m = tomllib.loads(Path(toml_path).read_text())
    urdf = ET.parse((Path(toml_path).parent / m["kinematics"]["urdf"]).resolve())
    speed = {j.get("name"): float(j.find("limit").get("velocity")) for j in urdf.iter("joint") if j.find("limit") is not None}
    names = [j["name"] for j in m["joints"]]
    vmax = np.array([min(speed[n], math.radians(j.get("max_velocity", math.inf))) for n, j in zip(names, m["joints"])])
    amax = np.array([math.radians(j["max_accel"]) for j in m["joints"]])
    path = dict(m["path"])
    for key, opt in (("max_feed_mm_s", "--max-feed"), ("max_accel_mm_s2", "--max-accel")):
        if opt in extra:
            path[key] = float(extra[extra.index(opt) + 1])
    return vmax, amax, path["max_feed_mm_s"], path["max_accel_mm_s2"], 1.0 / m["cycle"]["hz"]


def main():
    nurbs_plan, toml_path, program, *extra = sys.argv[1:]
    def take(option, default):
        if option not in extra:
            return default
        at = extra.index(option)
        value = extra[at + 1]
        del extra[at:at + 2]
        return value

    from_line = int(take("--from-line", 0))
    max_ratio = float(take("--max-ratio", math.inf))
    more = take("--with", None)
    edit = take("--edit", None)
    machine_dir = tempfile.TemporaryDirectory()
    if more is not None or edit is not None:
        source = Path(toml_path)
        m = tomllib.loads(source.read_text())
        urdf = (source.parent / m["kinematics"]["urdf"]).resolve()
        text = source.read_text().replace(f'urdf = "{m["kinematics"]["urdf"]}"', f'urdf = "{urdf}"', 1)
        toml_path = str(Path(machine_dir.name) / source.name)
        if edit is not None:
            old, new = edit.replace("\\n", "\n").split("|", 1)
            if old not in text:
                sys.exit(f"{source} has no {old!r}")
            text = text.replace(old, new, 1)
        if more is not None:
            text += "\n" + more.replace("\\n", "\n") + "\n"
        Path(toml_path).write_text(text)
    vmax, amax, v_path, a_path, cycle = machine_limits(toml_path, extra)
    with tempfile.TemporaryDirectory() as tmp:
        csv = Path(tmp) / "plan.csv"
        run = subprocess.run([nurbs_plan, program, "--machine", toml_path, "--csv", str(csv), *extra],
                             capture_output=True, text=True)
        if run.returncode != 0:
            sys.exit(f"nurbs-plan failed: {run.stdout}{run.stderr}")
        header = csv.read_text().split("\n", 1)[0].split(",")
        data = np.loadtxt(csv, delimiter=",", skiprows=1)
    col = {n: i for i, n in enumerate(header)}
    first = int(np.argmax(data[:, col["line"]] >= from_line))
    data = data[max(first - 1, 0):]  # from the rest the path starts at
    # A turn on the spot before the path (tool X onto the line) is no part of it: from where the tool point moves.
    xyz = data[:, [col["mx"], col["my"], col["mz"]]]
    moving = int(np.argmax(np.linalg.norm(xyz - xyz[0], axis=1) > 1e-9))
    data = data[max(moving - 1, 0):]
    t = data[:, col["t"]]
    q = np.radians(data[:, [col[f"j{i + 1}"] for i in range(len(vmax))]])
    p = data[:, [col["mx"], col["my"], col["mz"]]]
    duration = t[-1] - t[0]
    # nurbsd's own joints by differences at the cycle.
    dq = np.diff(q, axis=0) / cycle
    ddq = np.diff(q, n=2, axis=0) / cycle**2
    rounding = math.radians(1e-9)
    speed_ratio = float(np.max((np.abs(dq) - 2 * rounding / cycle) / vmax))
    accel_ratio = float(np.max((np.abs(ddq) - 4 * rounding / cycle**2) / amax))
    # The geometric path: q against the tool point's arc length, samples at least 0.2 mm apart.
    steps = np.linalg.norm(np.diff(p, axis=0), axis=1)
    s = np.concatenate([[0.0], np.cumsum(steps)])
    # Stretches between the rows where the plan is at rest (a stop lies on a setpoint: its feed is 0) or turns a
    # corner (the step's direction turns by more than 1 deg between two cycles): TOPP-RA parameterises each from
    # and to nurbsd's speed at its ends, so both pass a corner at the same speed.
    feed = data[:, col["feed"]]
    direction = np.diff(p, axis=0) / np.maximum(steps, 1e-300)[:, None]
    turn = np.concatenate([[0.0], np.einsum("ij,ij->i", direction[1:], direction[:-1]), [0.0]])
    cut = [0] + [r for r in range(1, len(s) - 1)
                 if feed[r] <= 1e-9 or (steps[r - 1] > 1e-9 and steps[r] > 1e-9 and turn[r] < math.cos(math.radians(1)))]
    cut.append(len(s) - 1)
    stretches = [(a, b) for a, b in zip(cut[:-1], cut[1:]) if s[b] - s[a] > 1e-6]
    v7 = np.append(vmax, v_path)
    a7 = np.append(amax, a_path)
    accel = constraint.JointAccelerationConstraint(np.vstack([-a7, a7]).T,
                                                   discretization_scheme=constraint.DiscretizationType.Interpolation)
    peer = peer_curved = 0.0
    for first, last in stretches:
        keep = [first]
        for r in range(first + 1, last + 1):
            if s[r] - s[keep[-1]] >= 0.2:
                keep.append(r)
        if len(keep) < 2:
            keep.append(last)
        keep[-1] = last
        s_k = s[keep] - s[first]
        if s_k[-1] < 1e-6:
            continue
        path = ta.SplineInterpolator(s_k, np.hstack([q[keep], s_k[:, None]]))
        grid = np.linspace(0, s_k[-1], max(50, min(4000, int(s_k[-1] / 0.25))))

        def fastest(speed):
            instance = algo.TOPPRA([speed, accel], path, gridpoints=grid, parametrizer="ParametrizeConstAccel")
            traj = instance.compute_trajectory(feed[first], feed[last])
            if traj is None:
                sys.exit(f"TOPP-RA found no parameterisation from row {first} to {last}")
            return float(traj.duration)

        # The comparison: joint limits, path speed and tangential acceleration only.
        peer += fastest(constraint.JointVelocityConstraint(np.vstack([-v7, v7]).T))
        # nurbsd's Cartesian model also bounds the normal acceleration on curves (v^2 k <= A): a speed limit on q7.
        k = np.linalg.norm(ta.SplineInterpolator(s_k, p[keep])(grid, 2), axis=1)

        def speeds(s_at, k=k, grid=grid):
            kk = float(np.interp(s_at, grid, k))
            v = min(v_path, math.sqrt(a_path / kk)) if kk > 1e-9 else v_path
            return np.vstack([-np.append(vmax, v), np.append(vmax, v)]).T

        peer_curved += fastest(constraint.JointVelocityConstraintVarying(speeds))
    ratio, ratio_curved = duration / peer, duration / peer_curved
    print(f"{duration:.6f} {peer:.6f} {ratio:.4f} {speed_ratio:.4f} {accel_ratio:.4f} {peer_curved:.6f} {ratio_curved:.4f}")
    if ratio_curved > max_ratio or speed_ratio > 1.0 or accel_ratio > 1.0:
        sys.exit(f"over a bound: duration ratio {ratio_curved:.4f} (bound {max_ratio}), joint speed {speed_ratio:.4f}, "
                 f"joint acceleration {accel_ratio:.4f} of the limits")


if __name__ == "__main__":
    main()
