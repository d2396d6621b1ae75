#!/usr/bin/python3
"""Scores preset imu on foot-mounted recordings with motion-capture truth.

    score_foot_mocap.py DIR [--cli PATH] [--workers 2] [--per-recording]

DIR holds the University of Toronto foot-mounted inertial navigation dataset's motion-capture
trials as MATLAB files (Wagstaff, Peretroukhin and Kelly, IEEE DataPort 2021,
doi:10.21227/v1z6-9z84; a LORD MicroStrain 3DM-GX3-25 on a shoe at 200 Hz, VICON truth), each
with `imu` (N x 6: specific force m/s^2, rate rad/s), `ts` (s) and `gt` (N x 3, m). They are
not in this repository (docs/pipeline.md §14.6 says why).

For every trial it writes a session file (t_s, ax_g … gz_dps, no button: a foot), runs
`accelnav-cli process SESSION --json`, and compares each stroke's `position_cm` with the
truth where the next stroke starts (the foot has landed and is still): both from the first
stroke's start, the estimate turned about z onto the truth by least squares (the heading at
the start is the sensor's, the truth's frame is the room's), and the estimate's y mirrored
(the truth's x–y are those of a frame whose z points down; its z is up). It prints per group
(walking, running, the rest) the median over trials of the RMS horizontal and vertical error
at the stances. Needs python3-numpy and python3-scipy.
"""

import argparse
import glob
import json
import math
import multiprocessing
import os
import statistics
import subprocess
import sys
import tempfile

try:
    import numpy as np
except ImportError as e:
    sys.exit(f"score_foot_mocap: needs python3-numpy ({e})")

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bench_harness import DEFAULT_CLI  # noqa: E402
STANDARD_GRAVITY = 9.80665

# The dataset's trials by what the foot does (from its truth: running trials have stances the
# walking γ never finds; the rest lift the foot 0.3–0.9 m in place).
RUNNING_PREFIXES = ("2017-11-27", "2017-12-15-18-00-40", "2017-12-15-18-01", "2017-12-15-18-02",
                    "2017-12-15-18-03")
WALKING_PREFIXES = ("2017-11-22", "2017-12-15-17", "2017-12-15-18-00-13", "2018-02-22")


def group_of(name):
    if name.startswith(RUNNING_PREFIXES):
        return "running"
    if name.startswith(WALKING_PREFIXES):
        return "walking"
    return "other"


def write_session(trial, path):
    t = trial["ts"].ravel()
    imu = trial["imu"]
    with open(path, "w") as out:
        out.write("t_s,ax_g,ay_g,az_g,gx_dps,gy_dps,gz_dps\n")
        for k in range(len(t)):
            a = imu[k, :3] / STANDARD_GRAVITY
            g = np.degrees(imu[k, 3:6])
            out.write("%.6f,%.6f,%.6f,%.6f,%.5f,%.5f,%.5f\n" % (t[k] - t[0], *a, *g))


def load_trial(mat):
    """One trial's MATLAB file (scipy is needed only here: foot_climb.py reads walks without it)."""
    try:
        import scipy.io
    except ImportError as e:
        sys.exit(f"score_foot_mocap: reading {mat} needs python3-scipy ({e})")
    return scipy.io.loadmat(mat)


def truth_at(t_s, times, positions):
    return np.array([np.interp(t_s, times, positions[:, axis]) for axis in range(3)])


def truth_at_landings(strokes, trial):
    """The truth where each stroke has landed (where the next one starts), from the first
    stroke's start."""
    times = trial["ts"].ravel() - trial["ts"].ravel()[0]
    truth = trial["gt"]
    landed = [strokes[i + 1]["start_s"] if i + 1 < len(strokes) else strokes[i]["end_s"] + 0.2
              for i in range(len(strokes))]
    origin = truth_at(strokes[0]["start_s"], times, truth)
    return np.array([truth_at(t, times, truth) - origin for t in landed])


def score(args):
    mat, cli = args
    name = os.path.splitext(os.path.basename(mat))[0]
    trial = load_trial(mat)
    with tempfile.TemporaryDirectory() as tmp:
        session = os.path.join(tmp, name + ".csv")
        write_session(trial, session)
        run = subprocess.run([cli, "process", session, "--json"], capture_output=True, text=True)
    if run.returncode != 0:
        return name, None, run.stderr.strip()
    strokes = json.loads(run.stdout)["strokes"]
    if not strokes:
        return name, None, "no strokes"
    want = truth_at_landings(strokes, trial)
    got = np.array([s["position_cm"] for s in strokes]) / 100.0
    got[:, 1] *= -1.0
    angle = math.atan2(float(np.sum(got[:, 0] * want[:, 1] - got[:, 1] * want[:, 0])),
                       float(np.sum(got[:, 0] * want[:, 0] + got[:, 1] * want[:, 1])))
    c, s = math.cos(angle), math.sin(angle)
    turned = got.copy()
    turned[:, 0] = c * got[:, 0] - s * got[:, 1]
    turned[:, 1] = s * got[:, 0] + c * got[:, 1]
    error = turned - want
    horizontal = math.sqrt(float(np.mean(error[:, 0] ** 2 + error[:, 1] ** 2)))
    vertical = math.sqrt(float(np.mean(error[:, 2] ** 2)))
    return name, (len(strokes), horizontal, vertical), ""


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[1])
    parser.add_argument("dir")
    parser.add_argument("--cli", default=DEFAULT_CLI)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--per-recording", action="store_true")
    args = parser.parse_args()
    trials = sorted(glob.glob(os.path.join(args.dir, "*.mat")))
    if not trials:
        sys.exit(f"score_foot_mocap: {args.dir}: no .mat trials")
    with multiprocessing.Pool(args.workers) as pool:
        results = pool.map(score, [(t, args.cli) for t in trials])
    groups = {}
    for name, result, why in results:
        if args.per_recording:
            print(f"{name} {group_of(name):8s} " + (f"{result[0]:3d} strokes, RMS horizontal {result[1]:.3f} m, "
                                                     f"vertical {result[2]:.3f} m" if result else f"failed: {why}"))
        groups.setdefault(group_of(name), []).append(result)
    for group in ("walking", "running", "other"):
        found = groups.get(group, [])
        scored = [r for r in found if r]
        if not found:
            continue
        print(f"{group}: {len(found)} recordings ({len(found) - len(scored)} without strokes), median RMS at the "
              f"stances: horizontal {statistics.median(r[1] for r in scored):.3f} m, "
              f"vertical {statistics.median(r[2] for r in scored):.3f} m")


if __name__ == "__main__":
    main()
