#!/usr/bin/python3
"""How much preset imu's foot climbs per metre walked, and what rotation would undo it.

    foot_climb.py [SESSION.csv ...] [--mocap DIR] [--cli PATH]

A SESSION is a closed walk without a button (x-io's data/xio-gait walks): its climb is the
last stroke's height over the distance walked. A --mocap DIR holds the motion-capture trials
that score_foot_mocap.py reads; for each walking trial the climb is the slope of the height
error at the stances against the horizontal distance the truth has walked.

The climb of docs/pipeline.md §14.6 behaves like the accelerometer turned from the gyro about
the foot's lateral axis, which zero-velocity updates cannot see. For each recording this turns
the accelerations by ±0.5° about the gyro's principal axis (the axis the foot pitches about),
through a calibration's `accel_rotation_deg`, fits the climb against the angle and prints the
angle that zeroes it, in the lateral sense: a positive angle turns the walking direction up.
Every recording is read as a walk on sloped ground (`# ground: sloped`, docs/formats.md §2.1):
on level ground the floor of §14.4 takes the climb out stride by stride, and there would be
nothing to measure. Needs python3-numpy (and python3-scipy for --mocap).
"""

import argparse
import glob
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile

try:
    import numpy as np
except ImportError as e:
    sys.exit(f"foot_climb: needs python3-numpy ({e})")

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from bench_harness import DEFAULT_CLI  # noqa: E402
from score_foot_mocap import group_of, load_trial, truth_at_landings, write_session  # noqa: E402

TRIAL_ANGLES_DEG = (-0.5, 0.0, 0.5)


def rotation_matrix(q):
    w, x, y, z = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def process(cli, session, rotation_deg):
    calibration = {"format": "accelnav-calibration", "version": 1, "model": "six-position",
                   "bias_g": [0, 0, 0], "scale": [1, 1, 1], "gyro_bias_dps": [0, 0, 0],
                   "accel_rotation_deg": [float(r) for r in rotation_deg]}
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "calibration.json")
        with open(path, "w") as out:
            json.dump(calibration, out)
        sloped = os.path.join(tmp, "sloped.csv")
        with open(session) as original, open(sloped, "w") as out:
            out.write("# ground: sloped\n" + original.read())
        run = subprocess.run([cli, "process", sloped, "--json", "--calibration", path],
                             capture_output=True, text=True)
    if run.returncode != 0:
        sys.exit(f"foot_climb: {session}: {run.stderr.strip()}")
    return json.loads(run.stdout)["strokes"]


def pitch_axis(session):
    """The gyro's principal axis (body frame) over the session's readings: the gyro columns
    are accelnav's g?_dps or x-io's "Gyroscope ? (deg/s)"."""
    with open(session) as f:
        header = f.readline().strip().split(",")
    columns = [i for i, name in enumerate(header) if re.fullmatch(r"g[xyz]_dps|Gyroscope [XYZ] \(deg/s\)", name)]
    rates = np.loadtxt(session, delimiter=",", skiprows=1, usecols=columns, comments="#")
    _, vectors = np.linalg.eigh(np.cov(rates.T))
    return vectors[:, -1]


def lateral_sense(strokes, axis):
    """+1 when `axis` points along up × forward over the strides, −1 when against it."""
    senses = []
    for before, stroke in zip(strokes, strokes[1:]):
        step = np.array(stroke["displacement_cm"], dtype=float)
        step[2] = 0.0
        if np.linalg.norm(step) < 30.0:
            continue
        body_from_nav = rotation_matrix(before["orientation_end"]).T
        forward = body_from_nav @ (step / np.linalg.norm(step))
        up = body_from_nav @ np.array([0.0, 0.0, 1.0])
        senses.append(float(np.cross(up, forward) @ axis))
    return float(np.sign(np.mean(senses))) if senses else 0.0


def closed_walk_climb(strokes):
    walked_m = sum(s["distance_cm"] for s in strokes) / 100.0
    return strokes[-1]["position_cm"][2] / 100.0 / walked_m


def mocap_climb(strokes, trial):
    want = truth_at_landings(strokes, trial)
    got = np.array([s["position_cm"] for s in strokes]) / 100.0
    walked = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(want[:, :2], axis=0), axis=1))]
    return float(np.polyfit(walked, got[:, 2] - want[:, 2], 1)[0])


def analyse(cli, session, climb_of):
    axis = pitch_axis(session)
    climbs, sense = [], 0.0
    for angle in TRIAL_ANGLES_DEG:
        strokes = process(cli, session, angle * axis)
        climbs.append(climb_of(strokes))
        if angle == 0.0:
            sense = lateral_sense(strokes, axis)
    slope, offset = np.polyfit(TRIAL_ANGLES_DEG, climbs, 1)
    return climbs[1], sense * (-offset / slope)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[1])
    parser.add_argument("sessions", nargs="*")
    parser.add_argument("--mocap")
    parser.add_argument("--cli", default=DEFAULT_CLI)
    args = parser.parse_args()
    results = []
    for session in args.sessions:
        results.append((os.path.basename(session), *analyse(args.cli, session, closed_walk_climb)))
    if args.mocap:
        for mat in sorted(glob.glob(os.path.join(args.mocap, "*.mat"))):
            name = os.path.splitext(os.path.basename(mat))[0]
            if group_of(name) != "walking":
                continue
            trial = load_trial(mat)
            with tempfile.TemporaryDirectory() as tmp:
                session = os.path.join(tmp, name + ".csv")
                write_session(trial, session)
                results.append((name, *analyse(args.cli, session, lambda s: mocap_climb(s, trial))))
    if not results:
        sys.exit("foot_climb: give a session or --mocap DIR")
    for name, climb, angle in results:
        print(f"{name}: climbs {1000 * climb:5.1f} mm/m; zeroed by {angle:+.2f} deg about the lateral axis")
    print(f"median over {len(results)}: climbs {1000 * statistics.median(r[1] for r in results):.1f} mm/m; "
          f"zeroed by {statistics.median(r[2] for r in results):+.2f} deg")


if __name__ == "__main__":
    main()
