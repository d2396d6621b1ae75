#!/usr/bin/python3
"""Independent simulator of the thesis experiment for accelnav (Python 3 + numpy only).

Written from the physics and from docs/pipeline.md §1 and docs/formats.md alone, to test accelnav's estimator on data
that does not come from its own simulator. See README.md in this directory.

    simulate_sets.py --out DIR --set NAME [--n 150] [--seed S]
    simulate_sets.py --list
    simulate_sets.py --self-check

Conventions (docs/pipeline.md §1): navigation frame n with z up, yaw 0; body frame b = sensor axes;
C_b^n = Ry(pitch)·Rx(roll); the accelerometer measures the specific force
f_b = (C_b^n)^T (a_n + [0, 0, g]) / g in g, so a still sensor lying flat reads (0, 0, +1).
Device model (docs/pipeline.md §3 full model inverted): raw = S·f_b + bias + noise, then quantised,
so that corrected = S^-1·(raw − bias) recovers f_b.
"""

import argparse
import datetime
import json
import math
import os
import sys
import zlib

import numpy as np
from numpy.polynomial import Polynomial

G = 9.80665          # m/s², docs/pipeline.md §1
FS = 120.0           # Hz, thesis sample rate
DEG = math.pi / 180.0

# --------------------------------------------------------------------------------------
# Sets
# --------------------------------------------------------------------------------------

BASE = dict(
    duration="thesis",        # thesis: N(0.57, 0.12) s within [0.3, 1.0]; wide: U[0.25, 1.5]
    length="thesis",          # thesis: 3 cm; wide: U[1, 6] cm
    direction="random",       # random: azimuth U[0, 360); y: along +y (the thesis's direction)
    profile="minjerk",        # minjerk | other (asymmetric 40 % peak or smoothed trapezoid)
    path="straight",          # straight | curved (lateral arc 5–10 % of L) | vertical (±2 mm bump)
    tilt="both",              # drift | turn | both | edges | none
    base_tilt_deg=5.0,        # initial roll and pitch U[-x, x]
    tremor=False,             # 8–12 Hz tremor, 0.2–2 mg and ≤ 0.05°
    bits=8,                   # 8: 64 counts/g clipped to [-128, 127]; 16: 16384 counts/g
    button="uniform",         # uniform: press t0 + U[-0.15, 0.35], release t1 + U[-0.15, 0.35]
                              # lag: press t0 + U[0.05, 0.25], release t1 + U[0.05, 0.25]
    mode="single",            # single: one stroke per file; multi: strokes_per_session per file
    strokes_per_session=10,
    rest=(0.6, 1.4),          # rest before and after each stroke, U[lo, hi] s
    device_errors=True,       # bias ±50 mg, scale 1 ± 5 %, cross-axis ±2 %
    noise_mg=(1.0, 6.0),      # white noise sd per axis per session, U[lo, hi] mg
    quantise=True,
    jitter_ms=0.5,            # time stamp jitter U[-x, x] ms around the 120 Hz grid
    default_cal="six",        # the calibration score.py uses unless told otherwise
    data_key=None,            # sets with the same data key hold the same sessions
)


def _set(description, **changes):
    config = dict(BASE)
    config.update(changes)
    config["description"] = description
    return config


SETS = {
    "thesis-drift": _set("thesis strokes (3 cm, 0.57 ± 0.12 s, random direction, minimum jerk); "
                         "tilt drifts at up to ±0.5 °/s per axis, no extra turn", tilt="drift"),
    "thesis-turn": _set("thesis strokes; tilt still in the rests, turns 1–2° during the motion "
                        "(linear in time or following the position)", tilt="turn"),
    "thesis-both": _set("thesis strokes; drift and turn together", tilt="both"),
    "thesis-both-full-cal": _set("the sessions of thesis-both, scored with the full calibration",
                                 tilt="both", default_cal="full", data_key="thesis-both"),
    "thesis-y-both": _set("thesis-both with every stroke along +y (the thesis's single direction)",
                          tilt="both", direction="y"),
    "wide-both": _set("lengths U[1, 6] cm, durations U[0.25, 1.5] s; drift and turn",
                      length="wide", duration="wide"),
    "curved-both": _set("thesis strokes bent into an arc, lateral deviation 5–10 % of L; "
                        "drift and turn", path="curved"),
    "vertical-both": _set("thesis strokes with a ±2 mm vertical bump (no net height change); "
                          "drift and turn", path="vertical"),
    "profile-both": _set("thesis strokes with other velocity profiles (asymmetric, peak at 40 %; "
                         "smoothed trapezoid); drift and turn", profile="other"),
    "turn-edges": _set("thesis strokes; the 1–2° turn starts/ends up to ±0.1 s outside the motion, "
                       "or follows a random smooth (possibly overshooting) shape", tilt="edges"),
    "tremor-both": _set("thesis-both plus 8–12 Hz physiological tremor (0.2–2 mg, ≤ 0.05°)",
                        tremor=True),
    "sixteen-bit-both": _set("thesis-both read in 16-bit mode (16384 counts/g at ±2 g)", bits=16),
    "lag-thesis": _set("thesis-both with the thesis-like button lag (press and release "
                       "50–250 ms after the motion's start and end)", button="lag"),
    "tilted-both": _set("thesis-both with the pointer held tilted up to ±30° in roll and pitch",
                        base_tilt_deg=30.0),
    "multi-stroke": _set("sessions of 10 thesis strokes each, rests 0.5–2 s, drift and turn",
                         mode="multi", rest=(0.5, 2.0)),
    "multi-stroke-wide": _set("sessions of 10 wide strokes each, rests 0.5–2 s, drift and turn",
                              mode="multi", rest=(0.5, 2.0), length="wide", duration="wide"),
    "ideal": _set("verification: thesis strokes, constant tilt, no noise, no quantisation, no "
                  "jitter, device errors calibrated exactly (cal_full is the true inverse)",
                  tilt="none", noise_mg=(0.0, 0.0), quantise=False, jitter_ms=0.0,
                  default_cal="full"),
}

# --------------------------------------------------------------------------------------
# Rotation and specific force (docs/pipeline.md §1)
# --------------------------------------------------------------------------------------


def rot_x(phi):
    c, s = math.cos(phi), math.sin(phi)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def rot_y(theta):
    c, s = math.cos(theta), math.sin(theta)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def c_b_n(roll, pitch):
    """C_b^n = Ry(pitch)·Rx(roll) for arrays of angles: shape (N, 3, 3)."""
    roll = np.atleast_1d(roll)
    pitch = np.atleast_1d(pitch)
    cr, sr = np.cos(roll), np.sin(roll)
    cp, sp = np.cos(pitch), np.sin(pitch)
    n = roll.shape[0]
    rx = np.zeros((n, 3, 3))
    rx[:, 0, 0] = 1.0
    rx[:, 1, 1] = cr
    rx[:, 1, 2] = -sr
    rx[:, 2, 1] = sr
    rx[:, 2, 2] = cr
    ry = np.zeros((n, 3, 3))
    ry[:, 0, 0] = cp
    ry[:, 0, 2] = sp
    ry[:, 1, 1] = 1.0
    ry[:, 2, 0] = -sp
    ry[:, 2, 2] = cp
    return ry @ rx


def specific_force_g(a_n, roll, pitch):
    """f_b in g from the navigation acceleration a_n (m/s², shape (N, 3)) and the tilt."""
    c = c_b_n(roll, pitch)
    v = a_n / G + np.array([0.0, 0.0, 1.0])
    return np.einsum("nji,nj->ni", c, v)      # C^T v per sample


def roll_pitch_of(f):
    """docs/pipeline.md §1, seed eqs. 5.15–5.16."""
    f = np.atleast_2d(f)
    roll = np.arctan2(f[:, 1], f[:, 2])
    pitch = np.arctan2(-f[:, 0], np.hypot(f[:, 1], f[:, 2]))
    return roll, pitch

# --------------------------------------------------------------------------------------
# Position profiles s(τ), τ in [0, 1], s(0) = 0, s(1) = 1, s' = s'' = 0 at both ends
# --------------------------------------------------------------------------------------


class PolyProfile:
    """Velocity ∝ τ^a (1 − τ)^b (a = b = 2 is minimum jerk; peak velocity at a/(a + b))."""

    def __init__(self, a, b, name):
        v = Polynomial([0.0, 1.0]) ** a * Polynomial([1.0, -1.0]) ** b
        s = v.integ()
        scale = s(1.0) - s(0.0)
        self.s = (s - s(0.0)) / scale
        self.v = v / scale
        self.acc = self.v.deriv()
        self.name = name

    def __call__(self, tau):
        tau = np.clip(tau, 0.0, 1.0)
        return self.s(tau), self.v(tau), self.acc(tau)


class TrapezoidProfile:
    """Smoothed trapezoid velocity: quintic smooth-step ramps over a fraction r at each end."""

    def __init__(self, r):
        self.r = r
        self.vmax = 1.0 / (1.0 - r)
        self.name = "trapezoid-%.2f" % r

    def __call__(self, tau):
        tau = np.clip(np.asarray(tau, dtype=float), 0.0, 1.0)
        r, vm = self.r, self.vmax
        h = lambda x: 10 * x**3 - 15 * x**4 + 6 * x**5
        dh = lambda x: 30 * x**2 - 60 * x**3 + 30 * x**4
        big_h = lambda x: 2.5 * x**4 - 3 * x**5 + x**6
        s = np.empty_like(tau)
        v = np.empty_like(tau)
        a = np.empty_like(tau)
        lo = tau < r
        hi = tau > 1.0 - r
        mid = ~(lo | hi)
        x = tau[lo] / r
        s[lo] = vm * r * big_h(x)
        v[lo] = vm * h(x)
        a[lo] = vm / r * dh(x)
        s[mid] = vm * (r / 2.0 + (tau[mid] - r))
        v[mid] = vm
        a[mid] = 0.0
        x = (1.0 - tau[hi]) / r
        s[hi] = 1.0 - vm * r * big_h(x)
        v[hi] = vm * h(x)
        a[hi] = -vm / r * dh(x)
        return s, v, a


MINJERK = PolyProfile(2, 2, "minimum-jerk")
ASYM40 = PolyProfile(2, 3, "asymmetric-40")

# --------------------------------------------------------------------------------------
# A session: strokes, tilt, tremor
# --------------------------------------------------------------------------------------


class Stroke:
    pass


def draw_duration(rng, kind):
    if kind == "wide":
        return rng.uniform(0.25, 1.5)
    while True:
        d = rng.normal(0.57, 0.12)
        if 0.3 <= d <= 1.0:
            return d


def draw_stroke(rng, cfg, t0, previous_release=-1.0):
    st = Stroke()
    st.t0 = t0
    st.T = draw_duration(rng, cfg["duration"])
    st.t1 = t0 + st.T
    st.L = 0.03 if cfg["length"] == "thesis" else rng.uniform(0.01, 0.06)    # m
    az = math.pi / 2.0 if cfg["direction"] == "y" else rng.uniform(0.0, 2.0 * math.pi)
    st.azimuth = az
    st.u = np.array([math.cos(az), math.sin(az), 0.0])
    st.w = np.array([-math.sin(az), math.cos(az), 0.0])
    if cfg["profile"] == "minjerk":
        st.profile = MINJERK
    elif rng.uniform() < 0.5:
        st.profile = ASYM40
    else:
        st.profile = TrapezoidProfile(rng.uniform(0.2, 0.35))
    st.lateral = 0.0      # peak lateral deviation, m (signed)
    st.bump = 0.0         # peak vertical deviation, m (signed)
    if cfg["path"] == "curved":
        st.lateral = rng.choice([-1.0, 1.0]) * rng.uniform(0.05, 0.10) * st.L
    elif cfg["path"] == "vertical":
        st.bump = rng.uniform(-0.002, 0.002)
    # button
    while True:
        if cfg["button"] == "lag":
            press = st.t0 + rng.uniform(0.05, 0.25)
            release = st.t1 + rng.uniform(0.05, 0.25)
        else:
            press = st.t0 + rng.uniform(-0.15, 0.35)
            release = st.t1 + rng.uniform(-0.15, 0.35)
        # the button is released for a moment (≥ 50 ms) between two strokes
        if release - press >= 0.1 and press >= previous_release + 0.05:
            break
    st.press, st.release = press, release
    # turn during the motion
    st.turn = np.zeros(2)
    st.turn_path = "none"
    if cfg["tilt"] in ("turn", "both", "edges"):
        angle = rng.uniform(1.0, 2.0) * DEG
        psi = rng.uniform(0.0, 2.0 * math.pi)
        st.turn = angle * np.array([math.cos(psi), math.sin(psi)])
        if cfg["tilt"] == "edges":
            if rng.uniform() < 0.5:
                st.turn_path = "edges"
                st.turn_a = st.t0 + rng.uniform(-0.1, 0.1)
                st.turn_b = st.t1 + rng.uniform(-0.1, 0.1)
            else:
                st.turn_path = "smooth"
                st.smooth = rng.uniform(-0.3, 0.3, size=3)
        else:
            st.turn_path = "time" if rng.uniform() < 0.5 else "progress"
    return st


def stroke_kinematics(st, t):
    """Position (m, relative to the stroke start), velocity and acceleration of one stroke."""
    tau = (t - st.t0) / st.T
    s, ds, dds = st.profile(tau)
    sd = ds / st.T
    sdd = dds / st.T**2
    g = 4.0 * s * (1.0 - s)
    gd = (4.0 - 8.0 * s) * sd
    gdd = -8.0 * sd**2 + (4.0 - 8.0 * s) * sdd
    pos = (st.L * s)[:, None] * st.u + (st.lateral * g)[:, None] * st.w
    vel = (st.L * sd)[:, None] * st.u + (st.lateral * gd)[:, None] * st.w
    acc = (st.L * sdd)[:, None] * st.u + (st.lateral * gdd)[:, None] * st.w
    pos[:, 2] += st.bump * g
    vel[:, 2] += st.bump * gd
    acc[:, 2] += st.bump * gdd
    return pos, vel, acc


def turn_fraction(st, t):
    """How much of the stroke's turn has happened at t (0 before, 1 after)."""
    if st.turn_path == "none":
        return np.zeros_like(t)
    if st.turn_path == "edges":
        return np.clip((t - st.turn_a) / (st.turn_b - st.turn_a), 0.0, 1.0)
    tau = np.clip((t - st.t0) / st.T, 0.0, 1.0)
    if st.turn_path == "time":
        return tau
    if st.turn_path == "progress":
        return st.profile(tau)[0]
    a1, a2, a3 = st.smooth
    return tau + a1 * np.sin(math.pi * tau) + a2 * np.sin(2 * math.pi * tau) + a3 * np.sin(3 * math.pi * tau)


class Session:
    def __init__(self, rng, cfg, n_strokes):
        self.cfg = cfg
        self.strokes = []
        t = rng.uniform(*cfg["rest"])
        release = -1.0
        for _ in range(n_strokes):
            st = draw_stroke(rng, cfg, t, release)
            release = st.release
            self.strokes.append(st)
            t = st.t1 + rng.uniform(*cfg["rest"])
        self.end = t
        # tilt: base, drift (piecewise linear, knots between strokes), turns, tremor
        b = cfg["base_tilt_deg"] * DEG
        self.base = rng.uniform(-b, b, size=2)
        knots = [0.0] + [0.5 * (a.t1 + c.t0) for a, c in zip(self.strokes, self.strokes[1:])] + [self.end + 1.0]
        self.knots = np.array(knots)
        if cfg["tilt"] in ("drift", "both"):
            self.rates = rng.uniform(-0.5, 0.5, size=(len(knots) - 1, 2)) * DEG
        else:
            self.rates = np.zeros((len(knots) - 1, 2))
        self.tremor = None
        if cfg["tremor"]:
            # translation: two sinusoids per axis, 0.2–1 mg each; rotation: one per angle
            self.tremor = dict(
                f=rng.uniform(8.0, 12.0, size=(2, 3)),
                a=rng.uniform(0.2e-3, 1.0e-3, size=(2, 3)) * G,
                ph=rng.uniform(0.0, 2 * math.pi, size=(2, 3)),
                fa=rng.uniform(8.0, 12.0, size=2),
                aa=rng.uniform(0.01, 0.05, size=2) * DEG,
                pha=rng.uniform(0.0, 2 * math.pi, size=2),
            )

    # -- tilt --------------------------------------------------------------------------
    def tilt(self, t):
        t = np.asarray(t, dtype=float)
        out = np.tile(self.base, (t.shape[0], 1))
        # drift: integral of a piecewise-constant rate
        angle_at_knot = np.vstack([np.zeros(2), np.cumsum(self.rates * np.diff(self.knots)[:, None], axis=0)])
        seg = np.clip(np.searchsorted(self.knots, t, side="right") - 1, 0, len(self.rates) - 1)
        out += angle_at_knot[seg] + self.rates[seg] * (t - self.knots[seg])[:, None]
        for st in self.strokes:
            out += turn_fraction(st, t)[:, None] * st.turn
        if self.tremor is not None:
            tr = self.tremor
            out += tr["aa"] * np.sin(2 * math.pi * tr["fa"] * t[:, None] + tr["pha"])
        return out     # radians, columns roll, pitch

    # -- kinematics --------------------------------------------------------------------
    def kinematics(self, t):
        t = np.asarray(t, dtype=float)
        pos = np.zeros((t.shape[0], 3))
        vel = np.zeros((t.shape[0], 3))
        acc = np.zeros((t.shape[0], 3))
        for st in self.strokes:
            # the profile holds s = 0 before the stroke and s = 1 after it, so the sum
            # chains the strokes end to end
            p, v, a = stroke_kinematics(st, t)
            pos += p
            vel += v
            acc += a
        if self.tremor is not None:
            tr = self.tremor
            w = 2 * math.pi * tr["f"]
            for k in range(2):
                arg = w[k] * t[:, None] + tr["ph"][k]
                acc += tr["a"][k] * np.sin(arg)
                vel += -tr["a"][k] / w[k] * np.cos(arg)
                pos += -tr["a"][k] / w[k] ** 2 * np.sin(arg)
        return pos, vel, acc

    def position(self, t):
        return self.kinematics(t)[0]

    def specific_force(self, t):
        _, _, acc = self.kinematics(t)
        tilt = self.tilt(t)
        return specific_force_g(acc, tilt[:, 0], tilt[:, 1])

# --------------------------------------------------------------------------------------
# Device
# --------------------------------------------------------------------------------------


class Device:
    def __init__(self, rng, cfg):
        self.bits = cfg["bits"]
        self.counts_per_g = 64.0 if self.bits == 8 else 16384.0
        self.lo, self.hi = (-128, 127) if self.bits == 8 else (-32768, 32767)
        self.quantise = cfg["quantise"]
        if cfg["device_errors"]:
            self.bias = rng.uniform(-0.050, 0.050, size=3)
            s = np.diag(rng.uniform(0.95, 1.05, size=3))
            off = rng.uniform(-0.02, 0.02, size=(3, 3))
            np.fill_diagonal(off, 0.0)
            self.matrix = s + off
        else:
            self.bias = np.zeros(3)
            self.matrix = np.eye(3)

    def read(self, f, noise_sd_g, rng):
        raw = f @ self.matrix.T + self.bias
        if np.any(noise_sd_g > 0):
            raw = raw + rng.normal(0.0, 1.0, size=raw.shape) * noise_sd_g
        if not self.quantise:
            return raw, 0
        counts = np.rint(raw * self.counts_per_g)
        clipped = int(np.count_nonzero((counts < self.lo) | (counts > self.hi)))
        counts = np.clip(counts, self.lo, self.hi)
        return counts / self.counts_per_g, clipped

# --------------------------------------------------------------------------------------
# Calibrations
# --------------------------------------------------------------------------------------

POSES = [("x+", 0, 1.0), ("x-", 0, -1.0), ("y+", 1, 1.0), ("y-", 1, -1.0), ("z+", 2, 1.0), ("z-", 2, -1.0)]


def six_position_calibration(rng, device, cfg):
    """Six still poses of ~3 s with a slightly imperfect alignment; seed eqs. 2.5–2.6."""
    noise = rng.uniform(*cfg["noise_mg"]) * 1e-3
    poses = []
    means = {}
    t = 0.0
    for label, axis, sign in POSES:
        duration = rng.uniform(2.8, 3.2)
        n = int(round(duration * FS))
        up = np.zeros(3)
        up[axis] = sign
        # misalignment of the pose: small rotation (≤ 1°) of the gravity direction
        err = rng.uniform(-1.0, 1.0, size=2) * DEG
        up = rot_x(err[0]) @ rot_y(err[1]) @ up
        f = np.tile(up, (n, 1))
        raw, _ = device.read(f, np.full(3, noise), rng)
        mean = raw.mean(axis=0)
        means[label] = mean
        poses.append(dict(label=label, mean_raw_g=[float(x) for x in mean],
                          std_mg=float(np.mean(raw.std(axis=0)) * 1e3), start_s=round(t, 6),
                          duration_s=round(n / FS, 6), samples=n))
        t += n / FS + 5.0
    bias = np.zeros(3)
    scale = np.zeros(3)
    for axis, name in enumerate("xyz"):
        gp = means[name + "+"][axis]
        gm = means[name + "-"][axis]
        bias[axis] = (gp + gm) / 2.0      # eq. 2.5
        scale[axis] = (gp - gm) / 2.0     # eq. 2.6
    res = []
    for p in poses:
        corrected = (np.array(p["mean_raw_g"]) - bias) / scale
        p["residual_mg"] = float((np.linalg.norm(corrected) - 1.0) * 1e3)
        res.append(p["residual_mg"])
    return dict(model="six-position", bias_g=bias, scale=scale, matrix=None,
                residual_mg=float(np.sqrt(np.mean(np.square(res)))), poses=poses)


def full_calibration(rng, device, exact):
    """matrix = S^-1 and bias from the device's true errors, plus a small estimation noise."""
    bias = device.bias.copy()
    s_est = device.matrix.copy()
    if not exact:
        bias += rng.normal(0.0, 0.5e-3, size=3)
        s_est += rng.normal(0.0, 5e-4, size=(3, 3))
    matrix = np.linalg.inv(s_est)
    poses = []
    residuals = []
    for label, axis, sign in POSES:
        up = np.zeros(3)
        up[axis] = sign
        mean = device.matrix @ up + device.bias
        corrected = matrix @ (mean - bias)
        r = float((np.linalg.norm(corrected) - 1.0) * 1e3)
        residuals.append(r)
        poses.append(dict(label=label, mean_raw_g=[float(x) for x in mean], std_mg=0.0,
                          start_s=0.0, duration_s=0.0, samples=0, residual_mg=r))
    return dict(model="full", bias_g=bias, scale=np.diag(s_est).copy(), matrix=matrix,
                residual_mg=float(np.sqrt(np.mean(np.square(residuals)))), poses=poses)


def calibration_json(cal, device, cfg):
    doc = {
        "format": "accelnav-calibration",
        "version": 1,
        "model": cal["model"],
        "bias_g": [float(x) for x in cal["bias_g"]],
        "scale": [float(x) for x in cal["scale"]],
    }
    if cal["matrix"] is not None:
        doc["matrix"] = [[float(x) for x in row] for row in cal["matrix"]]
    doc.update({
        "misalignment_deg": [0.0, 0.0, 0.0],
        "gravity_g": 1.0,
        "residual_mg": abs(cal["residual_mg"]),
        "poses": cal["poses"],
        "created": datetime.datetime(2026, 1, 1, tzinfo=datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
        "device": "ZSTAR3 MMA7456L",
        "range_g": 2,
        "resolution_mode": "%d-bit" % device.bits,
        "sensor_index": 0,
    })
    return doc

# --------------------------------------------------------------------------------------
# Writing a session
# --------------------------------------------------------------------------------------


def sample_times(rng, cfg, end):
    n = int(math.floor(end * FS)) + 1
    t = np.arange(n) / FS
    if cfg["jitter_ms"] > 0:
        t = t + rng.uniform(-cfg["jitter_ms"], cfg["jitter_ms"], size=n) * 1e-3
        t[0] = max(t[0], 0.0)
    return np.round(t, 6)      # the instant the physics is sampled at is the one written


def write_session(path, set_name, seed, index, t, raw, button, device):
    fmt = "%.6f" if (device.bits == 8 and device.quantise) else "%.10f"
    lines = [
        "# accelnav-session: 1",
        "# sample_rate_hz: 120",
        "# device: ZSTAR3 MMA7456L",
        "# range_g: 2",
        "# resolution_mode: %d-bit" % device.bits,
        "# simulator: accelnav independent_sim %s seed %d session %d" % (set_name, seed, index),
        "t_s,ax_g,ay_g,az_g,button",
    ]
    for k in range(t.shape[0]):
        lines.append("%.6f,%s,%s,%s,%d" % (t[k], fmt % raw[k, 0], fmt % raw[k, 1], fmt % raw[k, 2], button[k]))
    with open(path, "w", encoding="utf-8") as out:
        out.write("\n".join(lines) + "\n")


def generate_session(rng, cfg, n_strokes, device):
    session = Session(rng, cfg, n_strokes)
    noise = rng.uniform(*cfg["noise_mg"], size=3) * 1e-3
    t = sample_times(rng, cfg, session.end)
    f = session.specific_force(t)
    raw, clipped = device.read(f, noise, rng)
    button = np.zeros(t.shape[0], dtype=int)
    for st in session.strokes:
        button[(t >= st.press) & (t < st.release)] = 1
    return session, noise, t, raw, button, clipped


def truth_json(session, cfg, set_name, seed, index, device, noise, clipped):
    strokes = []
    fine_dt = 1e-4
    for i, st in enumerate(session.strokes):
        ends = np.array([st.t0, st.t1])
        p = session.position(ends)
        d = (p[1] - p[0]) * 100.0
        tilt = session.tilt(ends) / DEG
        tf = np.arange(st.t0, st.t1 + fine_dt, fine_dt)
        acc = session.kinematics(tf)[2]
        peak = float(np.max(np.linalg.norm(acc, axis=1)) / G)
        strokes.append({
            "index": i,
            "motion_start_s": st.t0,
            "motion_end_s": st.t1,
            "press_s": st.press,
            "release_s": st.release,
            "displacement_cm": [float(x) for x in d],
            "length_cm": float(np.linalg.norm(d)),
            "peak_accel_g": peak,
            "duration_s": st.T,
            "direction_deg": st.azimuth / DEG,
            "profile": st.profile.name,
            "lateral_deviation_cm": st.lateral * 100.0,
            "vertical_bump_cm": st.bump * 100.0,
            "press_lag_s": st.press - st.t0,
            "release_lag_s": st.release - st.t1,
            "turn_path": st.turn_path,
            "turn_deg": [float(x) for x in st.turn / DEG],
            "tilt_start_deg": {"roll": float(tilt[0, 0]), "pitch": float(tilt[0, 1])},
            "tilt_end_deg": {"roll": float(tilt[1, 0]), "pitch": float(tilt[1, 1])},
            "tilt_change_deg": float(np.hypot(*(tilt[1] - tilt[0]))),
        })
    return {
        "format": "accelnav-ground-truth",
        "version": 1,
        "seed": int(seed),
        "sample_rate_hz": FS,
        "device": {"bias_g": [float(x) for x in device.bias],
                   "sensor_matrix": [[float(x) for x in row] for row in device.matrix]},
        "simulator": "accelnav independent_sim",
        "set": set_name,
        "session": index,
        "noise_mg": [float(x) for x in noise * 1e3],
        "counts_per_g": device.counts_per_g if device.quantise else None,
        "clipped_samples": clipped,
        "drift_deg_per_s": [[float(x) for x in r] for r in session.rates / DEG],
        "strokes": strokes,
    }


def generate_set(out_dir, set_name, n, seed):
    cfg = SETS[set_name]
    key = cfg["data_key"] or set_name
    rng = np.random.default_rng([seed, zlib.crc32(key.encode())])
    os.makedirs(out_dir, exist_ok=True)
    device = Device(rng, cfg)
    cal_rng = np.random.default_rng([seed, zlib.crc32(key.encode()), 1])
    six = six_position_calibration(cal_rng, device, cfg)
    full = full_calibration(cal_rng, device, exact=not cfg["device_errors"] or set_name == "ideal")
    with open(os.path.join(out_dir, "cal_six.json"), "w", encoding="utf-8") as out:
        json.dump(calibration_json(six, device, cfg), out, indent=1)
    with open(os.path.join(out_dir, "cal_full.json"), "w", encoding="utf-8") as out:
        json.dump(calibration_json(full, device, cfg), out, indent=1)
    per = 1 if cfg["mode"] == "single" else cfg["strokes_per_session"]
    counts = [per] * (n // per) + ([n % per] if n % per else [])
    for index, k in enumerate(counts):
        session, noise, t, raw, button, clipped = generate_session(rng, cfg, k, device)
        write_session(os.path.join(out_dir, "session_%03d.csv" % index), set_name, seed, index, t, raw, button, device)
        with open(os.path.join(out_dir, "truth_%03d.json" % index), "w", encoding="utf-8") as out:
            json.dump(truth_json(session, cfg, set_name, seed, index, device, noise, clipped), out, indent=1)
    meta = {"set": set_name, "description": cfg["description"], "n_strokes": n, "sessions": len(counts),
            "seed": seed, "default_cal": cfg["default_cal"],
            "config": {k: v for k, v in cfg.items() if k != "description"}}
    with open(os.path.join(out_dir, "set.json"), "w", encoding="utf-8") as out:
        json.dump(meta, out, indent=1)
    return len(counts)

# --------------------------------------------------------------------------------------
# Self-check of the physics
# --------------------------------------------------------------------------------------


def self_check():
    ok = True

    def report(name, value, limit):
        nonlocal ok
        good = value <= limit
        ok &= good
        print("%-66s %.3e  (limit %.0e)  %s" % (name, value, limit, "ok" if good else "FAIL"))

    rng = np.random.default_rng(12345)
    # 1. docs/pipeline.md §1 closed forms and a still sensor flat
    f = specific_force_g(np.zeros((1, 3)), 0.0, 0.0)[0]
    report("still, flat: |f - (0, 0, 1)| (g)", float(np.abs(f - [0, 0, 1]).max()), 1e-15)
    roll = rng.uniform(-0.6, 0.6, 1000)
    pitch = rng.uniform(-0.6, 0.6, 1000)
    f = specific_force_g(np.zeros((1000, 3)), roll, pitch)
    closed = np.stack([-np.sin(pitch), np.sin(roll) * np.cos(pitch), np.cos(roll) * np.cos(pitch)], axis=1)
    report("still, tilted: f against seed eqs. 5.12-5.14 (g)", float(np.abs(f - closed).max()), 1e-14)
    report("still, tilted: | |f| - 1 | before device errors (g)", float(np.abs(np.linalg.norm(f, axis=1) - 1).max()), 1e-14)
    r2, p2 = roll_pitch_of(f)
    report("roll/pitch recovered by seed eqs. 5.15-5.16 (rad)", float(max(np.abs(r2 - roll).max(), np.abs(p2 - pitch).max())), 1e-14)
    c = c_b_n(np.array([0.3]), np.array([-0.2]))[0]
    report("C_b^n = Ry(pitch) Rx(roll) against explicit product", float(np.abs(c - rot_y(-0.2) @ rot_x(0.3)).max()), 1e-15)
    report("C_b^n orthonormal", float(np.abs(c @ c.T - np.eye(3)).max()), 1e-15)
    # 2. Profiles: boundary conditions and consistency of s, s', s''
    for prof in (MINJERK, ASYM40, TrapezoidProfile(0.27)):
        s, v, a = prof(np.array([0.0, 1.0]))
        report("profile %-16s s(0), 1 - s(1), s', s'' at ends" % prof.name,
               float(np.abs(np.concatenate([[s[0], 1 - s[1]], v, a])).max()), 1e-12)
        tau = np.linspace(0, 1, 200001)
        s, v, a = prof(tau)
        dv = np.gradient(s, tau)
        da = np.gradient(v, tau)
        report("profile %-16s ds/dtau and dv/dtau against numeric" % prof.name,
               float(max(np.abs(dv - v)[1:-1].max(), np.abs(da - a)[1:-1].max())), 1e-5)
    tau = np.linspace(0, 1, 100001)
    _, v, _ = ASYM40(tau)
    report("asymmetric profile: peak velocity at 40 % of the stroke", abs(tau[np.argmax(v)] - 0.4), 1e-5)
    # 3. Double integration of the nav acceleration reproduces the displacement
    worst = 0.0
    for name in ("wide-both", "curved-both", "vertical-both", "profile-both", "tremor-both", "multi-stroke"):
        cfg = SETS[name]
        srng = np.random.default_rng([7, zlib.crc32(name.encode())])
        session = Session(srng, cfg, 3 if cfg["mode"] == "multi" else 1)
        for st in session.strokes:
            dt = 2e-5
            n = int(math.ceil(st.T / dt))
            tt = st.t0 + np.arange(n + 1) * (st.T / n)
            p, vel, acc = session.kinematics(tt)
            h = st.T / n
            v = vel[0] + np.vstack([np.zeros(3), np.cumsum((acc[1:] + acc[:-1]) * h / 2, axis=0)])
            x = np.sum((v[1:] + v[:-1]) * h / 2, axis=0)
            truth = p[-1] - p[0]
            worst = max(worst, float(np.abs(x - truth).max()) * 100.0)
    report("double-integrated a_n minus true displacement (cm), 6 sets", worst, 1e-6)
    # 4. Turns: tilt constant in rests for 'turn', total turn equals the drawn angle
    cfg = SETS["thesis-turn"]
    srng = np.random.default_rng(3)
    session = Session(srng, cfg, 1)
    st = session.strokes[0]
    tilt = session.tilt(np.array([0.0, st.t0, st.t1, session.end]))
    report("turn set: tilt still through the rests (rad)", float(np.abs(tilt[0] - tilt[1]).max() + np.abs(tilt[2] - tilt[3]).max()), 1e-15)
    ang = np.hypot(*(tilt[2] - tilt[1])) / DEG
    report("turn set: total turn within 1-2 deg (deg outside)", max(0.0, 1 - ang, ang - 2), 1e-12)
    # 5. Device and six-position formulas: without noise the calibration is exact on the diagonal
    cfg = dict(SETS["thesis-both"])
    cfg["quantise"] = False
    cfg["noise_mg"] = (0.0, 0.0)
    drng = np.random.default_rng(5)
    dev = Device(drng, cfg)
    # remove pose misalignment effect by checking the formulas on exact poses
    means = {lab: dev.matrix @ (sign * np.eye(3)[ax]) + dev.bias for lab, ax, sign in POSES}
    bias = np.array([(means[a + "+"][i] + means[a + "-"][i]) / 2 for i, a in enumerate("xyz")])
    scale = np.array([(means[a + "+"][i] - means[a + "-"][i]) / 2 for i, a in enumerate("xyz")])
    report("six-position formulas recover bias and diag(S) exactly", float(max(np.abs(bias - dev.bias).max(), np.abs(scale - np.diag(dev.matrix)).max())), 1e-15)
    full = full_calibration(drng, dev, exact=True)
    fb = np.array([0.1, -0.3, 0.95])
    raw = dev.read(fb[None, :], np.zeros(3), drng)[0][0]
    report("full calibration: matrix (raw - bias) recovers f_b (g)", float(np.abs(full["matrix"] @ (raw - full["bias_g"]) - fb).max()), 1e-14)
    qdev = Device(drng, dict(cfg, quantise=True))
    q = qdev.read(np.array([[0.0, 0.0, 3.0], [0.0, 0.0, -3.0], [0.01, 0.0, 1.0]]), np.zeros(3), drng)[0]
    report("8-bit: readings on the 1/64 g grid, clipped to [-2, 127/64] g",
           float(np.abs(q * 64 - np.rint(q * 64)).max() + abs(q[:, 2].max() - 127 / 64) + abs(q[:, 2].min() + 2)), 1e-12)
    # 6. The whole chain at the samples: calibrate, rotate back with the true tilt, remove g
    cfg = SETS["tremor-both"]
    srng = np.random.default_rng(11)
    dev = Device(srng, dict(cfg, quantise=False))
    session = Session(srng, cfg, 1)
    t = sample_times(srng, cfg, session.end)
    raw = dev.read(session.specific_force(t), np.zeros(3), srng)[0]
    fb = (raw - dev.bias) @ np.linalg.inv(dev.matrix).T
    tilt = session.tilt(t)
    a_n = (np.einsum("nij,nj->ni", c_b_n(tilt[:, 0], tilt[:, 1]), fb) - [0.0, 0.0, 1.0]) * G
    report("samples: C_b^n S^-1 (raw - bias) - g  against true a_n (m/s^2)",
           float(np.abs(a_n - session.kinematics(t)[2]).max()), 1e-12)
    print("self-check:", "all ok" if ok else "FAILED")
    return ok


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", help="output directory (one directory per set is made inside it "
                    "unless --flat)")
    ap.add_argument("--set", action="append", help="set name (repeatable; 'all' for every set)")
    ap.add_argument("--n", type=int, default=150, help="strokes per set (default 150)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--flat", action="store_true", help="write the set's files directly into --out")
    ap.add_argument("--list", action="store_true", help="list the sets")
    ap.add_argument("--self-check", action="store_true", help="verify the physics and exit")
    args = ap.parse_args()
    if args.list:
        for name, cfg in SETS.items():
            print("%-22s %s" % (name, cfg["description"]))
        return 0
    if args.self_check:
        return 0 if self_check() else 1
    if not args.out or not args.set:
        ap.error("--out and --set are required")
    names = []
    for s in args.set:
        names.extend(SETS.keys() if s == "all" else [s])
    for name in names:
        if name not in SETS:
            ap.error("unknown set %r (see --list)" % name)
    if args.flat and len(names) > 1:
        ap.error("--flat takes one set")
    for name in names:
        d = args.out if args.flat else os.path.join(args.out, name)
        sessions = generate_set(d, name, args.n, args.seed)
        print("%s: %d strokes in %d sessions -> %s" % (name, args.n, sessions, d))
    return 0


if __name__ == "__main__":
    sys.exit(main())
