#!/usr/bin/python3
"""x-io's two walks rewritten as other loggers, mounts and rates would give them.

    walks_rewritten.py [--cli PATH] [--data DIR] [--sloped]

Real recordings come mounted either way up, stamped by a host or rounded to milliseconds,
with the gyro's output a period behind or ahead of the accelerometer's, from gyros that clip
below their range, at lower rates. Each row of the table is the same
two walks (data/xio-gait) with one such change written into a copy of the file, through
`accelnav-cli process FILE --json` with the defaults and no calibration. It prints where each
walk ends from its start, horizontal / vertical in mm, the strokes found, and the strokes
that carry a gyro-saturated warning (docs/pipeline.md §14.6). --sloped writes `# ground:
sloped` above each copy (docs/formats.md §2.1): no stride lands on the floor it left, and the
height shows what each change does to the climb. Needs python3-numpy.
"""

import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

try:
    import numpy as np
except ImportError as e:
    sys.exit(f"walks_rewritten: needs python3-numpy ({e})")

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bench_harness import DEFAULT_CLI, REPO  # noqa: E402

HEADER = ("Time (s),Gyroscope X (deg/s),Gyroscope Y (deg/s),Gyroscope Z (deg/s),"
          "Accelerometer X (g),Accelerometer Y (g),Accelerometer Z (g)")

UPSIDE_DOWN = np.diag([1.0, -1.0, -1.0])                                # turned 180° about x
TURNED_ABOUT_Z = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])


def rotated(walk, rotation):
    t, gyro, accel = walk
    return t, gyro @ rotation.T, accel @ rotation.T


def stamps_rounded(walk, quantum_s):
    t, gyro, accel = walk
    return np.round(t / quantum_s) * quantum_s, gyro, accel


def undoubled(walk):
    """Without the logger's doubled rows (a row repeated whole under its stamp)."""
    t, gyro, accel = walk
    sent = np.r_[True, np.diff(t) > 0]
    return t[sent], gyro[sent], accel[sent]


def host_stamped(walk, max_lateness_s, seed=3):
    """Each row stamped when a host took it, 0 to max_lateness_s after the sensor's instant
    (never before the row ahead of it). The logger's doubled rows are not sent."""
    t, gyro, accel = undoubled(walk)
    lateness = np.random.default_rng(seed).uniform(0.0, max_lateness_s, len(t))
    return np.maximum.accumulate(t + lateness), gyro, accel


def gyro_lagging(walk, rows):
    """Each row's gyro reading the one `rows` rows before it (negative: after it), as from a gyro
    whose output lags the accelerometer's by that many periods. The logger's doubled rows go
    first: moved apart, a double's two halves would read as two readings."""
    t, gyro, accel = undoubled(walk)
    return t, gyro[np.clip(np.arange(len(t)) - rows, 0, len(t) - 1)], accel


def gyro_clipped(walk, limit_dps):
    t, gyro, accel = walk
    return t, np.clip(gyro, -limit_dps, limit_dps), accel


def averaged(walk, factor):
    """Every `factor` rows averaged into one, as a sensor's own filter at a lower rate."""
    t, gyro, accel = walk
    n = len(t) // factor * factor
    return (t[:n].reshape(-1, factor).mean(1), gyro[:n].reshape(-1, factor, 3).mean(1),
            accel[:n].reshape(-1, factor, 3).mean(1))


REWRITES = [
    ("as recorded", lambda w: w),
    ("mounted upside down (180° about x)", lambda w: rotated(w, UPSIDE_DOWN)),
    ("mounted turned 90° about z", lambda w: rotated(w, TURNED_ABOUT_Z)),
    ("stamps rounded to 1 ms", lambda w: stamps_rounded(w, 0.001)),
    ("a host's stamps, 0–1 ms late", lambda w: host_stamped(w, 0.001)),
    ("a host's stamps, 0–2 ms late", lambda w: host_stamped(w, 0.002)),
    ("the gyro lagging the accelerometer by a period", lambda w: gyro_lagging(w, 1)),
    ("… leading it by a period", lambda w: gyro_lagging(w, -1)),
    ("… leading it by two", lambda w: gyro_lagging(w, -2)),
    ("gyro clipped at ±500 deg/s, no range stated", lambda w: gyro_clipped(w, 500.0)),
    ("averaged two to one (199 Hz)", lambda w: averaged(w, 2)),
    ("averaged four to one (100 Hz)", lambda w: averaged(w, 4)),
]


def read_walk(path):
    rows = np.loadtxt(path, delimiter=",", skiprows=1)
    return rows[:, 0], rows[:, 1:4], rows[:, 4:7]


def write_walk(walk, path, sloped=False):
    t, gyro, accel = walk
    header = ("# ground: sloped\n" if sloped else "") + HEADER
    np.savetxt(path, np.c_[t, gyro, accel], delimiter=",", header=header, comments="", fmt="%.6f")


def end_of(cli, path):
    run = subprocess.run([cli, "process", path, "--json"], capture_output=True, text=True)
    if run.returncode != 0:
        return f"refused: {run.stderr.strip()}"
    strokes = json.loads(run.stdout)["strokes"]
    x, y, z = strokes[-1]["position_cm"]
    saturated = sum("gyro-saturated" in s["warnings"] for s in strokes)
    return f"{10 * math.hypot(x, y):5.0f} / {10 * z:5.0f} mm, {len(strokes):2d} strokes, {saturated:2d} saturated"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--cli", default=DEFAULT_CLI)
    parser.add_argument("--data", default=os.path.join(REPO, "data", "xio-gait"))
    parser.add_argument("--sloped", action="store_true")
    args = parser.parse_args()
    walks = {name: read_walk(os.path.join(args.data, f"{name}_walk.csv")) for name in ("short", "long")}
    print(f"{'the walks rewritten':46s} | {'short walk: h / v, strokes':38s} | long walk")
    with tempfile.TemporaryDirectory() as tmp:
        for label, rewrite in REWRITES:
            ends = []
            for name, walk in walks.items():
                path = os.path.join(tmp, f"{name}.csv")
                write_walk(rewrite(walk), path, args.sloped)
                ends.append(end_of(args.cli, path))
            print(f"{label:46s} | {ends[0]:38s} | {ends[1]}", flush=True)


if __name__ == "__main__":
    main()
