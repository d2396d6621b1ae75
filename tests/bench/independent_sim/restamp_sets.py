#!/usr/bin/python3
"""Rewrites the time stamps of a held-out 6-axis set as a host would have taken them.

A copy of SET (written by simulate_imu_sets.py) goes to OUT with every recording's stamps
changed and its readings kept, so that score_imu.py can score the chain on stamps that are
not the sensor's instants (docs/pipeline.md §14.1):

    jitter   each stamp moved by U[-1.5, 1.5] ms (a host stamping rows as the bytes arrive)
    twice    1 % of the rows written twice, stamp and readings (a logger's doubles)
    burst    every stamp floored to a 16 ms poll (three or four 200 Hz rows share one)
    lost     1 % of the rows left out
    mixed    jitter, lost and twice together

    restamp_sets.py SET OUT --mode MODE [--seed S]
"""

import argparse
import math
import os
import shutil
import sys

import numpy as np

JITTER_S = 0.0015
POLL_S = 0.016
SHARE = 0.01


def restamp_rows(rows, mode, rng):
    """rows: lists of fields, the stamp first (as text). Returns the rewritten rows."""
    out = []
    last_s = -math.inf
    for fields in rows:
        t = float(fields[0])
        if mode in ("lost", "mixed") and rng.random() < SHARE:
            continue
        if mode in ("jitter", "mixed"):
            t += rng.uniform(-JITTER_S, JITTER_S)
        if mode == "burst":
            t = math.floor(t / POLL_S) * POLL_S
        t = max(t, last_s)   # the readers refuse stamps that go back
        last_s = t
        row = [("%.3f" % t) if mode == "burst" else ("%.6f" % t)] + fields[1:]
        out.append(row)
        if mode in ("twice", "mixed") and rng.random() < SHARE:
            out.append(list(row))
    return out


def restamp_file(path, mode, rng):
    with open(path) as f:
        lines = f.read().splitlines()
    head = [l for l in lines if l.startswith("#") or l.startswith("t_s")]
    rows = [l.split(",") for l in lines if l and not (l.startswith("#") or l.startswith("t_s"))]
    with open(path, "w") as f:
        f.write("\n".join(head + [",".join(r) for r in restamp_rows(rows, mode, rng)]) + "\n")


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("set_dir")
    parser.add_argument("out_dir")
    parser.add_argument("--mode", required=True, choices=["jitter", "twice", "burst", "lost", "mixed"])
    parser.add_argument("--seed", type=int, default=7)
    args = parser.parse_args(argv)
    if not os.path.isfile(os.path.join(args.set_dir, "set.json")):
        sys.exit("%s: not a set directory (no set.json)" % args.set_dir)
    shutil.rmtree(args.out_dir, ignore_errors=True)
    shutil.copytree(args.set_dir, args.out_dir)
    rng = np.random.default_rng(args.seed)
    for root, _, files in sorted(os.walk(args.out_dir)):
        for name in sorted(files):
            if name.endswith(".csv"):
                restamp_file(os.path.join(root, name), args.mode, rng)
            elif name in ("cal.json", "cal_tip.json", "one_axis_tip.json"):
                os.remove(os.path.join(root, name))   # score_imu.py fits them again
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
