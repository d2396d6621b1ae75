#!/usr/bin/python3
"""The end-point error of x-io's own walk-tracking method, and how it moves with its settings.

    xio_method.py [WALK.csv ...] [--sweep]

Our re-implementation, from its published description (data/xio-gait/README.md), of the
method behind x-io's numbers that issue 16's walk lines compare with: an attitude filter that
integrates the gyro and pulls the attitude toward the accelerometer's gravity with a gain
(raised at the start, the accelerometer ignored while it is more than a rejection angle from
the predicted gravity, a slow gyro offset tracker once the gyro has been quiet for 5 s); the
foot moving while the navigation-frame acceleration exceeds a threshold, widened by a margin
on each side; the velocity integrated, zeroed at rest, its drift removed linearly over each
moving period; the position integrated. With x-io's settings (gain 0.5, rejection 10°,
threshold 3 m/s², margin 0.1 s) it ends 84 / 427 mm from the start of the short and the long
walk (x-io publishes 82 / 421 mm). --sweep changes one setting at a time and prints where
each walk ends, horizontal and vertical: docs/pipeline.md §14.6 uses it to show how much of
that method's small vertical error is its settings. Needs python3-numpy.
"""

import argparse
import os
import sys

try:
    import numpy as np
except ImportError as e:
    sys.exit(f"xio_method: needs python3-numpy ({e})")

HERE = os.path.dirname(os.path.abspath(__file__))
WALKS = [os.path.join(HERE, "..", "..", "data", "xio-gait", name) for name in ("short_walk.csv", "long_walk.csv")]
STANDARD_GRAVITY = 9.81   # the method's own constant
NOMINAL_RATE_HZ = 400.0   # the method's constant for its sample counts
X_IO_SETTINGS = {"gain": 0.5, "rejection_deg": 10.0, "threshold_ms2": 3.0, "margin_s": 0.1}
SWEEP = [("margin_s", 0.05), ("margin_s", 0.2), ("threshold_ms2", 2.0), ("threshold_ms2", 5.0),
         ("gain", 0.1), ("gain", 2.0), ("rejection_deg", 3.0)]


def read_walk(path):
    data = np.loadtxt(path, delimiter=",", skiprows=1)
    return data[:, 0], data[:, 1:4], data[:, 4:7]   # t (s), gyro (deg/s), accelerometer (g)


def quaternion_product(a, b):
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return np.array([w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
                     w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2])


def rotate(q, v):
    w, x, y, z = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]]) @ v


class GyroOffsetTracker:
    """Follows the gyro's offset slowly once every axis has stayed within 3 deg/s for 5 s."""

    def __init__(self):
        self.offset = np.zeros(3)
        self.quiet_samples = 0
        self.coefficient = 2.0 * np.pi * 0.02 / NOMINAL_RATE_HZ

    def corrected(self, rate):
        if np.any(np.abs(rate - self.offset) > 3.0):
            self.quiet_samples = 0
        elif self.quiet_samples < 5 * NOMINAL_RATE_HZ:
            self.quiet_samples += 1
        else:
            self.offset += self.coefficient * (rate - self.offset)
        return rate - self.offset


def earth_acceleration(t, gyro_dps, accel_g, gain, rejection_deg):
    """Navigation-frame acceleration (m/s², gravity removed) from the attitude filter."""
    dt = np.r_[0.0, np.diff(t)]
    q = np.array([1.0, 0.0, 0.0, 0.0])
    ramped_gain, starting = 10.0, True
    rejection = (0.5 * np.sin(np.radians(rejection_deg))) ** 2
    recovery_period = int(5 * NOMINAL_RATE_HZ)
    trigger, timeout = 0, recovery_period
    offsets = GyroOffsetTracker()
    earth = np.zeros((len(t), 3))
    for k in range(len(t)):
        rate = offsets.corrected(gyro_dps[k])
        if starting:
            ramped_gain -= (10.0 - gain) * dt[k] / 3.0
            if ramped_gain < gain:
                ramped_gain, starting = gain, False
        w, x, y, z = q
        half_gravity = np.array([x * z - w * y, y * z + w * x, w * w - 0.5 + z * z])
        feedback = np.zeros(3)
        norm = np.linalg.norm(accel_g[k])
        if norm > 0.0:
            error = np.cross(accel_g[k] / norm, half_gravity)
            accepted = starting or error @ error <= rejection
            trigger += -9 if accepted else 1
            if trigger > timeout:
                timeout, accepted = 0, True
            else:
                timeout = recovery_period
            trigger = min(max(trigger, 0), recovery_period)
            if accepted:
                feedback = error * ramped_gain
        half_rate = np.radians(rate) * 0.5 + feedback
        q = q + quaternion_product(q, np.r_[0.0, half_rate * dt[k]])
        q /= np.linalg.norm(q)
        earth[k] = (rotate(q, accel_g[k]) - np.array([0.0, 0.0, 1.0])) * STANDARD_GRAVITY
    return earth


def moving_mask(earth, threshold_ms2, margin_s):
    moving = np.linalg.norm(earth, axis=1) > threshold_ms2
    margin = int(margin_s * NOMINAL_RATE_HZ)
    widened = moving.copy()
    for k in range(len(moving) - margin):
        widened[k] = moving[k:k + margin].any()
    result = widened.copy()
    for k in range(len(moving) - 1, margin, -1):
        result[k] = widened[k - margin:k].any()
    return result


def end_error(t, earth, moving):
    dt = np.r_[0.0, np.diff(t)]
    velocity = np.zeros_like(earth)
    for k in range(1, len(t)):
        velocity[k] = 0.0 if not moving[k] else velocity[k - 1] + dt[k] * earth[k]
    edges = np.diff(moving.astype(int))
    starts, ends = np.where(edges == 1)[0], np.where(edges == -1)[0]
    if len(ends) and len(starts) and ends[0] < starts[0]:
        ends = ends[1:]
    for start, end in zip(starts, ends):
        drift_per_sample = velocity[end - 1] / (end - start)
        velocity[start:end] -= np.arange(end - start)[:, None] * drift_per_sample
    position = np.cumsum(dt[:, None] * velocity, axis=0)
    return position[-1] - position[0]


def run(path, settings):
    t, gyro, accel = read_walk(path)
    earth = earth_acceleration(t, gyro, accel, settings["gain"], settings["rejection_deg"])
    error = end_error(t, earth, moving_mask(earth, settings["threshold_ms2"], settings["margin_s"]))
    return 1000.0 * np.linalg.norm(error), 1000.0 * np.hypot(error[0], error[1]), 1000.0 * error[2]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[1])
    parser.add_argument("walks", nargs="*", default=WALKS)
    parser.add_argument("--sweep", action="store_true")
    args = parser.parse_args()
    changes = [None] + (SWEEP if args.sweep else [])
    for change in changes:
        settings = dict(X_IO_SETTINGS)
        if change:
            settings[change[0]] = change[1]
        label = "x-io's settings" if not change else f"{change[0]} {change[1]:g}"
        ends = [run(path, settings) for path in args.walks]
        print(f"{label:20s} " + "   ".join(f"{os.path.basename(p)}: 3D {e[0]:6.1f} mm, horizontal {e[1]:6.1f}, "
                                           f"vertical {e[2]:+7.1f}" for p, e in zip(args.walks, ends)), flush=True)


if __name__ == "__main__":
    main()
