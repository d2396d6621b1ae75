#!/usr/bin/env python3
"""Speed and memory of preset imu (the 6-axis default of `accelnav-cli process`, docs/pipeline.md
§14) against the accelerometer-only default on the same 6-axis session (`--preset improved`,
the same file's accelerations). A benchmark that prints figures, never a timed test.

    tests/bench/bench_imu_speed.py [--cli PATH] [--reps N] [--keep DIR]

It simulates a one-hour 6-axis session (imu-square, 832 strokes, about 720,000 samples at
200 Hz) and a four-hour one, times both presets on the one-hour session in alternating runs
(so a busy machine slows both alike; the ratio is what counts), and measures preset imu's peak
RSS on both sessions (memory must not grow with the session's length).
Issue target: imu takes at most 3x the accelerometer-only default; memory flat."""
import argparse
import os
import statistics
import subprocess
import sys
import tempfile

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
from bench_harness import run  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    default_cli = os.environ.get("ACCELNAV_CLI", os.path.join(here, "..", "..", "build", "bench", "app", "accelnav-cli"))
    parser.add_argument("--cli", default=default_cli)
    parser.add_argument("--reps", type=int, default=5)
    parser.add_argument("--keep", help="simulate into this folder and keep it")
    args = parser.parse_args()
    if not os.access(args.cli, os.X_OK):
        sys.exit(f"bench_imu_speed: {args.cli} is not an executable (build it, or give --cli / ACCELNAV_CLI)")
    work = args.keep or tempfile.mkdtemp(prefix="accelnav-bench-imu.")
    os.makedirs(work, exist_ok=True)
    print(f"accelnav-cli: {args.cli}")
    print(f"machine:      {os.cpu_count()} cores, load average {' '.join(open('/proc/loadavg').read().split()[:3])}")
    sessions = {"hour1": 832, "hour4": 3328}
    for name, strokes in sessions.items():
        subprocess.run([args.cli, "simulate", "--scenario", "imu-square", "--strokes", str(strokes), "--seed", "2026",
                        "-o", os.path.join(work, name)], check=True, stdout=subprocess.DEVNULL)

    def process(name, preset=None):
        d = os.path.join(work, name)
        argv = [args.cli, "process", f"{d}/session.csv", "--calibration", f"{d}/calibration.json", "--json",
                "-o", f"{d}/{preset or 'imu'}.json"]
        return argv + (["--preset", preset] if preset else [])

    imu, improved = [], []
    for _ in range(args.reps):
        imu.append(run(process("hour1")))
        improved.append(run(process("hour1", "improved")))
    imu4 = run(process("hour4"))

    samples = sum(1 for line in open(os.path.join(work, "hour1", "session.csv"), "rb") if line[:1] not in (b"#", b"t"))
    median = lambda runs, k: statistics.median(r[k] for r in runs)
    print(f"\none-hour 6-axis session: {samples:,} samples, {sessions['hour1']} strokes; {args.reps} alternating runs\n")
    print(f"{'':34} {'best s':>8} {'median s':>9} {'median CPU s':>13} {'peak RSS MiB':>13}")
    for label, runs in (("preset imu (default), 1 h", imu), ("preset improved, 1 h", improved)):
        print(f"{label:34} {min(r[0] for r in runs):8.3f} {median(runs, 0):9.3f} {median(runs, 3):13.3f} "
              f"{max(r[1] for r in runs) / 1024:13.1f}")
    print(f"{'preset imu, 4 h':34} {imu4[0]:8.3f} {'':>9} {imu4[3]:13.3f} {imu4[1] / 1024:13.1f}")
    wall = median(imu, 0) / median(improved, 0)
    cpu = median(imu, 3) / median(improved, 3)
    rss1, rss4 = max(r[1] for r in imu), imu4[1]
    print(f"\nimu / improved: {wall:.1f}x wall, {cpu:.1f}x CPU (target <= 3x): {'met' if max(wall, cpu) <= 3 else 'NOT met'}")
    print(f"peak RSS 4 h / 1 h: {rss4 / rss1:.2f} (flat: {'met' if rss4 < 1.2 * rss1 else 'NOT met'})")
    if not args.keep:
        subprocess.run(["rm", "-rf", work], check=True)


if __name__ == "__main__":
    main()
