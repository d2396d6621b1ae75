#!/usr/bin/python3
"""Independent simulator of a 6-axis pointer (accelerometer + gyroscope) for accelnav.

Python 3 + numpy only. Written from rigid-body kinematics and from docs/formats.md §2–§3
alone; it shares no code with accelnav's C++ simulator (core/dsp). See README.md here.

    simulate_imu_sets.py --out DIR --set NAME [--n 20] [--seed 1]
    simulate_imu_sets.py --list
    simulate_imu_sets.py --self-check
    simulate_imu_sets.py --check-files DIR/imu-ideal

Frames: navigation n with z up; body b = the sensor axes; C (= C_nb) rotates body to
navigation. Every rotation happens about the pointer's tip, which is r (body frame, m) from
the sensor: sensor position p_s = p_tip − C r. With the body angular rate ω and its
derivative ω̇ (body frame), C' = C[ω×] and
    a_s = a_tip − C([ω̇×] + [ω×]²) r,      f_b = Cᵀ(a_s + [0, 0, g]) / g   (in g),
so a still sensor reads f_b = Cᵀ[0, 0, +1 g] (+1 g on an upward body axis), and the gyro
reads ω in deg/s (right-hand rule).
"""

import argparse
import glob
import json
import math
import os
import sys
import tempfile
import zlib

import numpy as np

from simulate_sets import ASYM40, MINJERK, TrapezoidProfile

G = 9.80665          # m/s²
FS = 200.0           # Hz
DEG = math.pi / 180.0
Z_UP = np.array([0.0, 0.0, 1.0])
DEVICE_NAME = "independent-sim 6-axis IMU"

# --------------------------------------------------------------------------------------
# Sets
# --------------------------------------------------------------------------------------

BASE = dict(
    sessions=20,
    sides=(3, 4, 5),              # polygon: triangle, square, pentagon
    side_cm=(2.4, 4.6),           # regular side U[lo, hi], then vertices jittered ±2 mm (sides 2–5 cm)
    plane_tilt_deg=(0.0, 5.0),    # drawing plane tilted U[lo, hi] about a random horizontal axis
    draw_turn_deg=(5.0, 30.0),    # turn while drawing, about a random axis
    tip_turn_deg=(30.0, 180.0),   # turn about the vertical through the still tip between strokes
    tip_turn_probability=0.7,     # per gap between strokes (the first gap always has one)
    rest_s=(0.5, 2.0),
    lag_s=(0.0, 0.15),            # press and release after the motion's start and end
    button=True,
    tremor=False,
    range_g=4,
    quantise=True,
    accel_noise_mg=(1.0, 4.0),
    gyro_noise_dps=(0.05, 0.2),
    gyro_walk_dps_per_sqrt_s=(0.005, 0.02),
    jitter_ms=0.2,
    description="",
)


def _set(description, **changes):
    config = dict(BASE)
    config.update(changes)
    config["description"] = description
    return config


SETS = {
    "imu-pointer": _set("polygons of 2–5 cm sides drawn by the tip, 5–30° turns while drawing, "
                        "turns of 30–180° about the still tip between strokes, ±4 g, 200 Hz"),
    "imu-tilted-plane": _set("imu-pointer drawn on a plane tilted 10–25°", plane_tilt_deg=(10.0, 25.0)),
    "imu-big-turns": _set("imu-pointer with 20–30° turns while drawing and a 150–180° turn about "
                          "the tip before every stroke", draw_turn_deg=(20.0, 30.0),
                          tip_turn_deg=(150.0, 180.0), tip_turn_probability=1.0),
    "imu-tremor": _set("imu-pointer with hand tremor (8–12 Hz, tip 0.2–1 mg, 0.01–0.05° about "
                       "each body axis) throughout", tremor=True),
    "imu-8g": _set("imu-pointer read at ±8 g (4096 counts/g)", range_g=8),
    "imu-no-button": _set("imu-pointer without a button column (rests must be detected)",
                          button=False),
    "imu-ideal": _set("verification: no noise, no quantisation, no jitter, no bias walk; device "
                      "errors present", quantise=False, accel_noise_mg=(0.0, 0.0),
                      gyro_noise_dps=(0.0, 0.0), gyro_walk_dps_per_sqrt_s=(0.0, 0.0), jitter_ms=0.0),
}

# --------------------------------------------------------------------------------------
# Rotations
# --------------------------------------------------------------------------------------


def skew(v):
    """[v×] for v of shape (3,) or (N, 3)."""
    v = np.asarray(v, dtype=float)
    out = np.zeros(v.shape[:-1] + (3, 3))
    out[..., 0, 1] = -v[..., 2]
    out[..., 0, 2] = v[..., 1]
    out[..., 1, 0] = v[..., 2]
    out[..., 1, 2] = -v[..., 0]
    out[..., 2, 0] = -v[..., 1]
    out[..., 2, 1] = v[..., 0]
    return out


def exp_axis(axis, angle):
    """Rotation by angle (rad, scalar or (N,)) about the unit axis (Rodrigues)."""
    k = skew(axis)
    angle = np.asarray(angle, dtype=float)
    s = np.sin(angle)[..., None, None]
    c = np.cos(angle)[..., None, None]
    return np.eye(3) + s * k + (1.0 - c) * (k @ k)


def exp_vec(v):
    angle = float(np.linalg.norm(v))
    if angle < 1e-300:
        return np.eye(3)
    return exp_axis(v / angle, angle)


def log_rot(r):
    """(unit axis, angle) of a rotation with angle < 180°."""
    w = np.array([r[2, 1] - r[1, 2], r[0, 2] - r[2, 0], r[1, 0] - r[0, 1]]) / 2.0
    s = float(np.linalg.norm(w))
    angle = math.atan2(s, (np.trace(r) - 1.0) / 2.0)      # exact near 0, unlike acos
    if s < 1e-300:
        return np.array([0.0, 0.0, 1.0]), 0.0
    return w / s, angle


def rot_between(a, b):
    """The smallest rotation taking unit vector a to unit vector b (not antiparallel)."""
    a = a / np.linalg.norm(a)
    b = b / np.linalg.norm(b)
    axis = np.cross(a, b)
    s = np.linalg.norm(axis)
    if s < 1e-15:
        return np.eye(3)
    return exp_axis(axis / s, math.atan2(s, float(a @ b)))


def quat_wxyz(r):
    """Unit quaternion [w, x, y, z] of a rotation matrix (w ≥ 0)."""
    t = np.trace(r)
    if t > 0:
        s = math.sqrt(t + 1.0) * 2.0
        q = [0.25 * s, (r[2, 1] - r[1, 2]) / s, (r[0, 2] - r[2, 0]) / s, (r[1, 0] - r[0, 1]) / s]
    else:
        i = int(np.argmax(np.diag(r)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = math.sqrt(1.0 + r[i, i] - r[j, j] - r[k, k]) * 2.0
        q = [0.0] * 4
        q[0] = (r[k, j] - r[j, k]) / s
        q[1 + i] = 0.25 * s
        q[1 + j] = (r[j, i] + r[i, j]) / s
        q[1 + k] = (r[k, i] + r[i, k]) / s
    q = np.array(q)
    return q if q[0] >= 0 else -q


def heading_rad(c):
    """Heading: the direction of the body x axis projected on the horizontal (= ZYX yaw)."""
    return math.atan2(c[1, 0], c[0, 0])


def random_unit(rng):
    v = rng.normal(size=3)
    return v / np.linalg.norm(v)


def tilt_unit(rng, u, max_deg):
    """u turned by up to max_deg about a random axis perpendicular to it."""
    w = np.cross(u, random_unit(rng))
    w /= np.linalg.norm(w)
    return exp_axis(w, rng.uniform(0.0, max_deg) * DEG) @ u

# --------------------------------------------------------------------------------------
# Scalar functions of time: value, first and second derivative (all analytic)
# --------------------------------------------------------------------------------------


class Ramp:
    """total · s((t − t0)/(t1 − t0)): 0 before t0, total after t1, s a C² profile."""

    def __init__(self, t0, t1, total, profile):
        self.t0, self.t1, self.total, self.profile = t0, t1, total, profile

    def __call__(self, t):
        T = self.t1 - self.t0
        s, v, a = self.profile((t - self.t0) / T)
        return self.total * s, self.total * v / T, self.total * a / T**2


class Sines:
    """Σ A sin(2π f t + φ)."""

    def __init__(self, amps, freqs, phases):
        self.a = np.asarray(amps, float)
        self.w = 2.0 * math.pi * np.asarray(freqs, float)
        self.p = np.asarray(phases, float)

    def __call__(self, t):
        arg = np.outer(t, self.w) + self.p
        s, c = np.sin(arg), np.cos(arg)
        return s @ self.a, c @ (self.a * self.w), -(s @ (self.a * self.w**2))


def smoothstep(x):
    x = np.clip(x, 0.0, 1.0)
    return (10 * x**3 - 15 * x**4 + 6 * x**5, 30 * x**2 - 60 * x**3 + 30 * x**4,
            60 * x - 180 * x**2 + 120 * x**3)


class WindowedSine:
    """A·w(t)·sin(2π f (t − ta) + φ), w rising smoothly over [ta, ta + r], falling over [tb − r, tb]."""

    def __init__(self, amp, freq, phase, ta, tb, r):
        self.a, self.w, self.p, self.ta, self.tb, self.r = amp, 2 * math.pi * freq, phase, ta, tb, r

    def __call__(self, t):
        up, dup, ddup = smoothstep((t - self.ta) / self.r)
        dn, ddn, dddn = smoothstep((self.tb - t) / self.r)
        w = up * dn
        dw = dup / self.r * dn - up * ddn / self.r
        ddw = ddup / self.r**2 * dn - 2 * dup * ddn / self.r**2 + up * dddn / self.r**2
        arg = self.w * (t - self.ta) + self.p
        s, c = np.sin(arg), np.cos(arg)
        return (self.a * w * s, self.a * (dw * s + w * self.w * c),
                self.a * (ddw * s + 2 * dw * self.w * c - w * self.w**2 * s))

# --------------------------------------------------------------------------------------
# Rigid-body motion: attitude as a product of factors, the tip's path, the lever arm
# --------------------------------------------------------------------------------------


class Attitude:
    """C(t) = F1 F2 … Fk; each factor a constant rotation or exp(θ(t) u) with constant u.

    For a product P = A·B with body rates ω_A, ω_B (each in its own right frame):
    ω_P = Bᵀω_A + ω_B and ω̇_P = Bᵀω̇_A − ω_B × (Bᵀω_A) + ω̇_B, folded from the left.
    """

    def __init__(self):
        self.factors = []

    def constant(self, r):
        self.factors.append(("const", np.array(r, float), None))

    def turn(self, axis, fn):
        self.factors.append(("axis", np.asarray(axis, float) / np.linalg.norm(axis), fn))

    def __call__(self, t):
        n = t.shape[0]
        c = np.broadcast_to(np.eye(3), (n, 3, 3)).copy()
        w = np.zeros((n, 3))
        wd = np.zeros((n, 3))
        for kind, x, fn in self.factors:
            if kind == "const":
                r, wf, wdf = np.broadcast_to(x, (n, 3, 3)), np.zeros((n, 3)), np.zeros((n, 3))
            else:
                th, dth, ddth = fn(t)
                r, wf, wdf = exp_axis(x, th), dth[:, None] * x, ddth[:, None] * x
            w_rot = np.einsum("nji,nj->ni", r, w)
            wd = np.einsum("nji,nj->ni", r, wd) - np.cross(wf, w_rot) + wdf
            w = w_rot + wf
            c = c @ r
        return c, w, wd


class TipPath:
    """p_tip(t) = p0 + Σ d_k s_k(t) + Σ_axes e_i tremor_i(t), with velocity and acceleration."""

    def __init__(self, p0):
        self.p0 = np.asarray(p0, float)
        self.moves = []

    def move(self, d, fn):
        self.moves.append((np.asarray(d, float), fn))

    def __call__(self, t):
        p = np.tile(self.p0, (t.shape[0], 1))
        v = np.zeros_like(p)
        a = np.zeros_like(p)
        for d, fn in self.moves:
            s, ds, dds = fn(t)
            p += s[:, None] * d
            v += ds[:, None] * d
            a += dds[:, None] * d
        return p, v, a


class Motion:
    def __init__(self, attitude, tip, lever_b):
        self.attitude, self.tip, self.r = attitude, tip, np.asarray(lever_b, float)

    def state(self, t):
        """Everything at the instants t: C, ω_b, ω̇_b (rad/s, rad/s²), tip and sensor kinematics (m)."""
        t = np.atleast_1d(np.asarray(t, float))
        c, w, wd = self.attitude(t)
        p, v, a = self.tip(t)
        wr = np.cross(w, self.r)
        lever_acc_b = np.cross(wd, self.r) + np.cross(w, wr)
        return dict(c=c, w=w, wd=wd, tip_p=p, tip_v=v, tip_a=a,
                    sensor_p=p - np.einsum("nij,j->ni", c, self.r),
                    sensor_v=v - np.einsum("nij,nj->ni", c, wr),
                    sensor_a=a - np.einsum("nij,nj->ni", c, lever_acc_b))

    def readings(self, t):
        """True specific force (g) and body rate (deg/s) at t."""
        s = self.state(t)
        f = np.einsum("nji,nj->ni", s["c"], s["sensor_a"] + G * Z_UP) / G
        return f, s["w"] / DEG, s


class Choreography:
    """Builds a Motion step by step: rests, turns, strokes; keeps the attitude after each step."""

    def __init__(self, c0, lever_b, p0=(0.0, 0.0, 0.0)):
        self.att = Attitude()
        self.att.constant(c0)
        self.tip = TipPath(p0)
        self.c = np.array(c0, float)          # attitude once every step so far has finished
        self.p = np.array(p0, float)
        self.t = 0.0
        self.lever = np.asarray(lever_b, float)

    def rest(self, duration):
        self.t += duration

    def turn_nav(self, axis_n, angle, t0, t1, profile=MINJERK):
        """Turn about a navigation-frame axis through the tip over [t0, t1]; earlier turns must be over."""
        axis_b = self.c.T @ (np.asarray(axis_n, float) / np.linalg.norm(axis_n))
        self.att.turn(axis_b, Ramp(t0, t1, angle, profile))
        self.c = self.c @ exp_axis(axis_b, angle)

    def move(self, d, t0, t1, profile):
        self.tip.move(d, Ramp(t0, t1, 1.0, profile))
        self.p = self.p + d

    def motion(self):
        return Motion(self.att, self.tip, self.lever)

# --------------------------------------------------------------------------------------
# The device: accelerometer and gyroscope errors, noise, resolution, range, time stamps
# --------------------------------------------------------------------------------------


class Device:
    def __init__(self, rng, cfg):
        self.cfg = cfg
        self.accel_bias = rng.uniform(-0.030, 0.030, 3)                       # g
        off = rng.uniform(-0.01, 0.01, (3, 3))
        np.fill_diagonal(off, 0.0)
        self.accel_matrix = np.diag(1.0 + rng.uniform(-0.02, 0.02, 3)) + off   # raw = S f + b
        self.accel_noise = rng.uniform(*cfg["accel_noise_mg"], 3) * 1e-3      # g per sample
        self.range_g = float(cfg["range_g"])
        self.counts_per_g = 32768.0 / self.range_g
        self.gyro_bias = rng.uniform(-2.0, 2.0, 3)                            # dps at turn-on
        self.gyro_scale = 1.0 + rng.uniform(-0.01, 0.01, 3)
        self.gyro_noise = rng.uniform(*cfg["gyro_noise_dps"], 3)              # dps per sample
        self.gyro_walk = rng.uniform(*cfg["gyro_walk_dps_per_sqrt_s"])        # dps/√s
        self.gyro_range = 500.0
        self.counts_per_dps = 32768.0 / self.gyro_range
        # the tip: 8–15 cm from the sensor, mostly along −x or +z with up to 15° of spread
        self.tip_axis = "-x" if rng.uniform() < 0.5 else "+z"
        base = np.array([-1.0, 0.0, 0.0]) if self.tip_axis == "-x" else np.array([0.0, 0.0, 1.0])
        self.tip_length = rng.uniform(0.08, 0.15)
        self.lever = tilt_unit(rng, base, 15.0) * self.tip_length            # m, body frame

    def full_model_leftover_deg(self):
        """The rotation a full calibration (M upper triangular) cannot remove: S = U·Q, angle of Q."""
        p = np.eye(3)[::-1]
        q, r = np.linalg.qr((p @ self.accel_matrix).T)     # RQ decomposition by reversal
        u = p @ r.T @ p
        q = p @ q.T
        d = np.diag(np.sign(np.diag(u)))
        q = d @ q
        return log_rot(q if np.linalg.det(q) > 0 else -q)[1] / DEG

    def read(self, rng, f_g, w_dps, t):
        """Raw accelerometer (g) and gyro (dps) readings, quantised and clipped; counts of clipped samples."""
        n = t.shape[0]
        acc = f_g @ self.accel_matrix.T + self.accel_bias + rng.normal(size=(n, 3)) * self.accel_noise
        walk = np.zeros((n, 3))
        if self.gyro_walk > 0 and n > 1:
            steps = rng.normal(size=(n - 1, 3)) * self.gyro_walk * np.sqrt(np.diff(t))[:, None]
            walk[1:] = np.cumsum(steps, axis=0)
        bias = self.gyro_bias + walk
        gyr = w_dps * self.gyro_scale + bias + rng.normal(size=(n, 3)) * self.gyro_noise
        clipped = [0, 0]
        if self.cfg["quantise"]:
            out = []
            for k, (x, per) in enumerate(((acc, self.counts_per_g), (gyr, self.counts_per_dps))):
                counts = np.rint(x * per)
                clipped[k] = int(np.count_nonzero((counts < -32768) | (counts > 32767)))
                out.append(np.clip(counts, -32768, 32767) / per)
            acc, gyr = out
        return acc, gyr, bias, clipped

    def truth(self):
        return {
            "accel_bias_g": self.accel_bias.tolist(),
            "accel_sensor_matrix": self.accel_matrix.tolist(),
            "accel_noise_mg": (self.accel_noise * 1e3).tolist(),
            "range_g": self.range_g,
            "accel_counts_per_g": self.counts_per_g if self.cfg["quantise"] else None,
            "accel_rotation_left_by_full_model_deg": self.full_model_leftover_deg(),
            "gyro_bias_dps": self.gyro_bias.tolist(),
            "gyro_scale": self.gyro_scale.tolist(),
            "gyro_noise_dps": self.gyro_noise.tolist(),
            "gyro_bias_walk_dps_per_sqrt_s": self.gyro_walk,
            "gyro_range_dps": self.gyro_range,
            "gyro_counts_per_dps": self.counts_per_dps if self.cfg["quantise"] else None,
            "tip_axis": self.tip_axis,
            "tip_length_cm": self.tip_length * 100.0,
            "tip_offset_cm": (self.lever * 100.0).tolist(),
        }


def sample_times(rng, cfg, end):
    n = int(math.floor(end * FS)) + 1
    t = np.arange(n) / FS
    if cfg["jitter_ms"] > 0:
        t = t + rng.uniform(-cfg["jitter_ms"], cfg["jitter_ms"], n) * 1e-3
        t[0] = max(t[0], 0.0)
    return np.round(t, 6)       # the physics is sampled at the instant written


def write_recording(path, header_note, t, acc, gyr, button, device, with_button=True):
    lines = ["# accelnav-session: 1",
             "# sample_rate_hz: 200",
             "# device: " + DEVICE_NAME,
             "# range_g: %g" % device.range_g,
             "# gyro_range_dps: %g" % device.gyro_range,
             "# simulator: " + header_note,
             "t_s,ax_g,ay_g,az_g,gx_dps,gy_dps,gz_dps" + (",button" if with_button else "")]
    for k in range(t.shape[0]):
        row = "%.6f,%.9f,%.9f,%.9f,%.6f,%.6f,%.6f" % (t[k], acc[k, 0], acc[k, 1], acc[k, 2],
                                                     gyr[k, 0], gyr[k, 1], gyr[k, 2])
        lines.append(row + (",%d" % button[k] if with_button else ""))
    with open(path, "w", encoding="utf-8") as out:
        out.write("\n".join(lines) + "\n")

# --------------------------------------------------------------------------------------
# The pointer held in the hand
# --------------------------------------------------------------------------------------


def pointer_attitude(rng, device):
    """A pen grip: the tip 30–60° below the horizontal, the body x axis at least 17° off vertical;
    yawed so the body x axis points along navigation +x (the reference frame of the truth)."""
    for _ in range(1000):
        e = rng.uniform(30.0, 60.0) * DEG
        if device.tip_axis == "-x":
            c = exp_axis([0, 1, 0], -e) @ exp_axis([1, 0, 0], rng.uniform(-20, 20) * DEG)
        else:
            c = exp_axis([0, 1, 0], math.pi / 2 + e) @ exp_axis([0, 0, 1], rng.uniform(-90, 90) * DEG)
        tip_n = c @ (device.lever / np.linalg.norm(device.lever))
        if -tip_n[2] > math.sin(25 * DEG) and math.hypot(c[0, 0], c[1, 0]) > 0.3:
            return exp_axis(Z_UP, -heading_rad(c)) @ c
    raise RuntimeError("no pen grip found")


def tip_elevation_deg(c, lever):
    d = c @ (lever / np.linalg.norm(lever))
    return -math.degrees(math.asin(max(-1.0, min(1.0, d[2]))))


def pick_profile(rng):
    u = rng.uniform()
    if u < 0.5:
        return MINJERK
    if u < 0.75:
        return ASYM40
    return TrapezoidProfile(rng.uniform(0.2, 0.35))


def polygon_vertices(rng, cfg):
    """Vertices (m) of a closed polygon from the origin back to it, in a slightly tilted plane."""
    n = int(rng.choice(cfg["sides"]))
    side = rng.uniform(*cfg["side_cm"]) / 100.0
    direction = rng.uniform(0, 2 * math.pi)
    sense = rng.choice([-1.0, 1.0])
    pts = [np.zeros(2)]
    for k in range(n - 1):
        a = direction + sense * 2 * math.pi * k / n
        pts.append(pts[-1] + side * np.array([math.cos(a), math.sin(a)]))
    pts = [pts[0]] + [p + rng.uniform(-0.002, 0.002, 2) for p in pts[1:]] + [np.zeros(2)]
    tilt = rng.uniform(*cfg["plane_tilt_deg"]) * DEG
    axis = exp_axis(Z_UP, rng.uniform(0, 2 * math.pi)) @ np.array([1.0, 0.0, 0.0])
    plane = exp_axis(axis, tilt)
    return [plane @ np.array([p[0], p[1], 0.0]) for p in pts], n, tilt / DEG


def add_tremor(rng, chor, end):
    """Tip tremor (exact, in the truth) and a body-axis wobble about the tip."""
    for k in range(3):
        f = rng.uniform(8, 12, 2)
        acc = rng.uniform(0.2e-3, 1e-3, 2) * G                 # m/s² amplitude
        chor.tip.move(np.eye(3)[k], Sines(acc / (2 * math.pi * f)**2, f, rng.uniform(0, 2 * math.pi, 2)))
    for k in range(3):
        chor.att.turn(np.eye(3)[k], Sines([rng.uniform(0.01, 0.05) * DEG], [rng.uniform(8, 12)],
                                          [rng.uniform(0, 2 * math.pi)]))


def session_motion(rng, cfg, device):
    """The session's choreography: a polygon drawn by the tip, turns while drawing and about the tip."""
    c0 = pointer_attitude(rng, device)
    chor = Choreography(c0, device.lever)
    verts, sides, plane_tilt = polygon_vertices(rng, cfg)
    chor.rest(rng.uniform(1.5, 2.5))
    strokes, tip_turns = [], []
    release = -1.0
    for k in range(sides):
        turn_before = None
        if k > 0 and (k == 1 or rng.uniform() < cfg["tip_turn_probability"]):
            angle = rng.choice([-1.0, 1.0]) * rng.uniform(*cfg["tip_turn_deg"]) * DEG
            t0 = chor.t
            t1 = t0 + 0.8 + 1.2 * abs(angle) / math.pi
            chor.turn_nav(Z_UP, angle, t0, t1, pick_profile(rng))
            chor.t = t1
            turn_before = {"start_s": t0, "end_s": t1, "angle_deg": angle / DEG}
            tip_turns.append(turn_before)
            chor.rest(rng.uniform(*cfg["rest_s"]))
        d = verts[k + 1] - verts[k]
        T = float(np.clip(0.4 + 12.0 * np.linalg.norm(d) + rng.normal(0, 0.08), 0.45, 1.4))
        t0, t1 = chor.t, chor.t + T
        profile = pick_profile(rng)
        # the turn while drawing: about a random axis, keeping the tip 15–75° below the horizontal
        for _ in range(200):
            axis_n = random_unit(rng)
            angle = rng.uniform(*cfg["draw_turn_deg"]) * DEG
            if 15 < tip_elevation_deg(exp_axis(axis_n, angle) @ chor.c, device.lever) < 75:
                break
        else:
            axis_n = Z_UP
        if rng.uniform() < 0.5:
            path, ta, tb, tprof = "with-stroke", t0, t1, profile
        else:
            path, ta, tb, tprof = "own-window", t0 + rng.uniform(0, 0.25) * T, t1 - rng.uniform(0, 0.25) * T, MINJERK
        chor.turn_nav(axis_n, angle, ta, tb, tprof)
        chor.move(d, t0, t1, profile)
        chor.t = t1
        while True:
            press = t0 + rng.uniform(*cfg["lag_s"])
            rel = t1 + rng.uniform(*cfg["lag_s"])
            if rel - press >= 0.1 and press >= release + 0.05:
                break
        release = rel
        strokes.append(dict(t0=t0, t1=t1, press=press, release=rel, profile=profile.name, d=d,
                            start=verts[k], end=verts[k + 1], turn_before=turn_before,
                            turn={"angle_deg": angle / DEG, "axis_n": axis_n.tolist(), "path": path,
                                  "start_s": ta, "end_s": tb}))
        chor.rest(rng.uniform(*cfg["rest_s"]))
    chor.rest(rng.uniform(1.0, 2.0))
    if cfg["tremor"]:
        add_tremor(rng, chor, chor.t)
    return chor, strokes, tip_turns, sides, plane_tilt, verts


def calibration_motion(rng, device):
    """Six axis poses (each within 2° of its axis) and six free poses, held 2.2–3 s, with transitions
    of 1–1.8 s that turn the pointer and move it by up to 3 cm. The sensor is the tracked point."""
    axes = [np.eye(3)[0], np.eye(3)[1], np.eye(3)[2], -np.eye(3)[0], -np.eye(3)[1], -np.eye(3)[2]]
    ups = [tilt_unit(rng, a, 2.0) for a in axes]
    diagonals = [np.array([sx, sy, sz]) / math.sqrt(3) for sx in (1, -1) for sy in (1, -1) for sz in (1, -1)]
    order = rng.permutation(8)[:6]
    free = [tilt_unit(rng, diagonals[i], 5.0) for i in order]
    while free:                      # the nearest free pose next, so no transition nears 180°
        k = int(np.argmax([u @ ups[-1] for u in free]))
        ups.append(free.pop(k))
    c0 = exp_axis(Z_UP, rng.uniform(0, 2 * math.pi)) @ rot_between(ups[0], Z_UP)
    chor = Choreography(c0, np.zeros(3))
    poses = []
    for k, up in enumerate(ups):
        hold = rng.uniform(2.2, 3.0)
        poses.append({"start_s": chor.t, "end_s": chor.t + hold, "up_body": up.tolist(),
                      "label": ["x+", "y+", "z+", "x-", "y-", "z-"][k] if k < 6 else "free"})
        chor.rest(hold)
        if k + 1 == len(ups):
            break
        rb = exp_axis(ups[k], rng.uniform(-30, 30) * DEG) @ rot_between(ups[k + 1], ups[k])
        axis_b, angle = log_rot(rb)
        t0, t1 = chor.t, chor.t + rng.uniform(1.0, 1.8)
        chor.turn_nav(chor.c @ axis_b, angle, t0, t1)
        chor.move(random_unit(rng) * rng.uniform(0.0, 0.03), t0, t1, MINJERK)
        chor.t = t1
    return chor, poses


def pivot_motion(rng, device, two_axes=True):
    """The tip held in a divot, the pointer swept about two horizontal axes (each ±10–20°, 0.25–0.45 Hz
    and 1.3–1.7 times that) for ~15 s, 2–3 s of rest at both ends."""
    c0 = pointer_attitude(rng, device)
    yaw = rng.uniform(0, 2 * math.pi)
    ax1 = exp_axis(Z_UP, yaw) @ np.array([1.0, 0.0, 0.0])
    ax2 = np.cross(Z_UP, ax1)
    ta = rng.uniform(2.0, 3.0)
    tb = ta + rng.uniform(14.0, 16.0)
    f1 = rng.uniform(0.25, 0.45)
    amps = rng.uniform(10.0, 20.0, 2) * DEG
    att = Attitude()
    att.turn(ax1, WindowedSine(amps[0], f1, rng.uniform(0, 2 * math.pi), ta, tb, 1.5))
    if two_axes:
        att.turn(ax2, WindowedSine(amps[1], f1 * rng.uniform(1.3, 1.7), rng.uniform(0, 2 * math.pi), ta, tb, 1.5))
    att.constant(c0)
    motion = Motion(att, TipPath(np.zeros(3)), device.lever)
    return motion, tb + rng.uniform(2.0, 3.0), {"sweep_start_s": ta, "sweep_end_s": tb,
                                                "amplitude_deg": (amps / DEG).tolist() if two_axes else [amps[0] / DEG]}

# --------------------------------------------------------------------------------------
# A set
# --------------------------------------------------------------------------------------


def record(rng, cfg, device, motion, end):
    t = sample_times(rng, cfg, end)
    f, w, state = motion.readings(t)
    acc, gyr, bias, clipped = device.read(rng, f, w, t)
    return t, acc, gyr, bias, clipped, state


def stroke_truth(motion, st, index, start_c):
    ends = motion.state(np.array([st["t0"], st["t1"]]))
    c_end = ends["c"][1]
    disp = (ends["tip_p"][1] - ends["tip_p"][0]) * 100.0
    fine = np.arange(st["t0"], st["t1"], 1e-3)
    rate = motion.state(fine)["w"]
    return {
        "index": index,
        "motion_start_s": st["t0"], "motion_end_s": st["t1"], "duration_s": st["t1"] - st["t0"],
        "press_s": st["press"], "release_s": st["release"],
        "press_lag_s": st["press"] - st["t0"], "release_lag_s": st["release"] - st["t1"],
        "profile": st["profile"],
        "length_cm": float(np.linalg.norm(disp)),
        "displacement_cm": disp.tolist(),
        "start_position_cm": (ends["tip_p"][0] * 100.0).tolist(),
        "end_position_cm": (ends["tip_p"][1] * 100.0).tolist(),
        "sensor_displacement_cm": ((ends["sensor_p"][1] - ends["sensor_p"][0]) * 100.0).tolist(),
        "heading_end_deg": heading_rad(c_end) / DEG,
        "heading_change_deg": math.remainder(heading_rad(c_end) - heading_rad(start_c), 2 * math.pi) / DEG,
        "orientation_end": quat_wxyz(c_end).tolist(),
        "tip_elevation_end_deg": tip_elevation_deg(c_end, motion.r),
        "peak_rate_dps": float(np.max(np.linalg.norm(rate, axis=1)) / DEG),
        "turn_while_drawing": st["turn"],
        "turn_about_tip_before": st["turn_before"],
    }


def generate_session(out_dir, set_name, cfg, seed, index):
    rng = np.random.default_rng([seed, zlib.crc32(set_name.encode()), index])
    device = Device(rng, cfg)
    note = "accelnav independent_sim imu %s seed %d session %d" % (set_name, seed, index)
    os.makedirs(out_dir, exist_ok=True)

    chor, poses = calibration_motion(rng, device)
    t, acc, gyr, _, clip_cal, _ = record(rng, cfg, device, chor.motion(), chor.t)
    write_recording(os.path.join(out_dir, "calibration_session.csv"), note + " calibration",
                    t, acc, gyr, np.zeros(t.shape[0], int), device)

    pivots = {}
    for name, two in (("pivot_session.csv", True), ("pivot_one_axis.csv", False)):
        motion, end, info = pivot_motion(rng, device, two)
        t, acc, gyr, _, clip_piv, st = record(rng, cfg, device, motion, end)
        info["tip_drift_mm"] = float(np.max(np.linalg.norm(st["tip_p"] - st["tip_p"][0], axis=1)) * 1e3)
        info["clipped_samples"] = clip_piv
        pivots[name] = info
        write_recording(os.path.join(out_dir, name), note + " pivot", t, acc, gyr, np.zeros(t.shape[0], int), device)

    chor, strokes, tip_turns, sides, plane_tilt, verts = session_motion(rng, cfg, device)
    motion = chor.motion()
    t, acc, gyr, bias, clipped, state = record(rng, cfg, device, motion, chor.t)
    button = np.zeros(t.shape[0], int)
    for st in strokes:
        button[(t >= st["press"]) & (t < st["release"])] = 1
    write_recording(os.path.join(out_dir, "session.csv"), note, t, acc, gyr, button, device, cfg["button"])

    start_c = motion.state(np.array([0.0]))["c"][0]
    truth_strokes = [stroke_truth(motion, st, i, start_c) for i, st in enumerate(strokes)]
    truth = {
        "format": "accelnav-independent-imu-truth",
        "version": 1,
        "simulator": "accelnav independent_sim imu",
        "set": set_name, "seed": seed, "session": index,
        "sample_rate_hz": FS,
        "files": {"session": "session.csv", "calibration": "calibration_session.csv",
                  "pivot": "pivot_session.csv", "pivot_one_axis": "pivot_one_axis.csv"},
        "frame": "navigation frame of the reference (the session's start): origin the tip, z up, "
                 "x the horizontal direction of the body x axis, y = z × x",
        "device": device.truth(),
        "reference_orientation": quat_wxyz(start_c).tolist(),
        "gyro_bias_start_dps": bias[0].tolist(),
        "gyro_bias_end_dps": bias[-1].tolist(),
        "clipped_samples": {"accel": clipped[0], "gyro": clipped[1]},
        "calibration": {"poses": poses, "clipped_samples": clip_cal},
        "pivot": pivots["pivot_session.csv"],
        "pivot_one_axis": pivots["pivot_one_axis.csv"],
        "polygon": {"sides": sides, "plane_tilt_deg": plane_tilt,
                    "vertices_cm": [(v * 100.0).tolist() for v in verts]},
        "turns_about_tip": tip_turns,
        "has_button": cfg["button"],
        "duration_s": float(t[-1]),
        "strokes": truth_strokes,
    }
    with open(os.path.join(out_dir, "truth.json"), "w", encoding="utf-8") as out:
        json.dump(truth, out, indent=1)
    return len(strokes)


def generate_set(out_dir, set_name, n, seed):
    cfg = SETS[set_name]
    total = 0
    for index in range(n):
        total += generate_session(os.path.join(out_dir, "session_%03d" % index), set_name, cfg, seed, index)
    meta = {"set": set_name, "description": cfg["description"], "sessions": n, "strokes": total,
            "seed": seed, "config": {k: v for k, v in cfg.items() if k != "description"}}
    with open(os.path.join(out_dir, "set.json"), "w", encoding="utf-8") as out:
        json.dump(meta, out, indent=1)
    return total

# --------------------------------------------------------------------------------------
# Self-check of the physics
# --------------------------------------------------------------------------------------


def integrate_gyro(motion, t0, t1, h):
    """Integrates q' = ½ q ⊗ (0, ω) with RK4 from the true attitude at t0; returns the attitude at t1."""
    n = int(math.ceil((t1 - t0) / h))
    h = (t1 - t0) / n
    tt = t0 + np.arange(2 * n + 1) * (h / 2)
    w = motion.state(tt)["w"]
    q = quat_wxyz(motion.state(np.array([t0]))["c"][0])

    def qdot(q, w):
        a, b, c, d = q
        x, y, z = w
        return 0.5 * np.array([-b * x - c * y - d * z, a * x + c * z - d * y, a * y - b * z + d * x, a * z + b * y - c * x])

    for k in range(n):
        w0, wm, w1 = w[2 * k], w[2 * k + 1], w[2 * k + 2]
        k1 = qdot(q, w0)
        k2 = qdot(q + h / 2 * k1, wm)
        k3 = qdot(q + h / 2 * k2, wm)
        k4 = qdot(q + h * k3, w1)
        q = q + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        q /= np.linalg.norm(q)
    a, b, c, d = q
    return np.array([[1 - 2 * (c * c + d * d), 2 * (b * c - a * d), 2 * (b * d + a * c)],
                     [2 * (b * c + a * d), 1 - 2 * (b * b + d * d), 2 * (c * d - a * b)],
                     [2 * (b * d - a * c), 2 * (c * d + a * b), 1 - 2 * (b * b + c * c)]])


def double_integrate(motion, t0, t1, h):
    """Sensor path from C f_b g − g ẑ, nested trapezoids at h and 2h, Richardson-combined."""
    n = 2 * int(math.ceil((t1 - t0) / (2 * h)))
    tt = np.linspace(t0, t1, n + 1)
    f, _, st = motion.readings(tt)
    a = np.einsum("nij,nj->ni", st["c"], f) * G - G * Z_UP
    ends = []
    for step in (1, 2):
        aa = a[::step]
        hh = (t1 - t0) / (n // step)
        v = st["sensor_v"][0] + np.vstack([np.zeros(3), np.cumsum((aa[1:] + aa[:-1]) * hh / 2, axis=0)])
        p = st["sensor_p"][0] + np.vstack([np.zeros(3), np.cumsum((v[1:] + v[:-1]) * hh / 2, axis=0)])
        ends.append(p)
    p_fine = ends[0][::2]
    return tt[::2], (4 * p_fine - ends[1]) / 3, st


def self_check():
    ok = True

    def report(name, value, limit):
        nonlocal ok
        good = value <= limit
        ok &= good
        print("%-76s %.3e  (limit %.0e)  %s" % (name, value, limit, "ok" if good else "FAIL"))

    cfg = dict(SETS["imu-pointer"], tremor=False)
    rng = np.random.default_rng(2024)
    device = Device(rng, cfg)
    chor, strokes, tip_turns, *_ = session_motion(rng, cfg, device)
    motion = chor.motion()

    # 1. Rotation helpers
    r = exp_vec(np.array([0.3, -0.7, 1.1]))
    report("exp: orthonormal, det 1", float(np.abs(r @ r.T - np.eye(3)).max() + abs(np.linalg.det(r) - 1)), 1e-15)
    axis, angle = log_rot(r)
    report("log(exp(v)) = v", float(np.abs(axis * angle - [0.3, -0.7, 1.1]).max()), 1e-14)
    q = quat_wxyz(r)
    a, b, c, d = q
    rq = np.array([[1 - 2 * (c * c + d * d), 2 * (b * c - a * d), 2 * (b * d + a * c)],
                   [2 * (b * c + a * d), 1 - 2 * (b * b + d * d), 2 * (c * d - a * b)],
                   [2 * (b * d - a * c), 2 * (c * d + a * b), 1 - 2 * (b * b + c * c)]])
    report("quaternion [w,x,y,z] gives back the matrix", float(np.abs(rq - r).max()), 1e-15)

    # 2. At rest |f| = 1 g and f = Cᵀ[0, 0, 1]; the reference frame
    busy = [(s["turn"]["start_s"], s["turn"]["end_s"]) for s in strokes] + \
           [(x["start_s"], x["end_s"]) for x in tip_turns] + [(s["t0"], s["t1"]) for s in strokes]
    tt = np.linspace(0, chor.t, 20001)
    still = np.ones(tt.shape, bool)
    for lo, hi in busy:
        still &= ~((tt >= lo) & (tt <= hi))
    f, w, st = motion.readings(tt[still])
    report("at rest: | |f| - 1 | (g)", float(np.abs(np.linalg.norm(f, axis=1) - 1).max()), 1e-14)
    report("at rest: f - C^T [0,0,1] (g), gyro (deg/s)",
           float(np.abs(f - st["c"][:, 2, :]).max() + np.abs(w).max()), 1e-14)
    c0 = motion.state(np.array([0.0]))["c"][0]
    report("reference: body x horizontal along +x (heading 0)", abs(heading_rad(c0)), 1e-15)
    report("reference: tip at the origin (cm)", float(np.abs(motion.state(np.array([0.0]))["tip_p"]).max()), 1e-15)

    # 3. Rates: C' = C[ω×] and ω̇ against finite differences
    tt = np.linspace(0.5, chor.t - 0.5, 4001)
    h = 1e-6
    s0, sp, sm = motion.state(tt), motion.state(tt + h), motion.state(tt - h)
    cdot = (sp["c"] - sm["c"]) / (2 * h)
    report("C' = C [w x] (finite differences, 1/s)", float(np.abs(cdot - s0["c"] @ skew(s0["w"])).max()), 1e-7)
    report("w' (finite differences, rad/s^2)", float(np.abs((sp["w"] - sm["w"]) / (2 * h) - s0["wd"]).max()), 1e-5)

    # 4. Integrating the gyro reproduces the attitude over the whole session
    c_int = integrate_gyro(motion, 0.0, chor.t, 2e-3)
    c_end = motion.state(np.array([chor.t]))["c"][0]
    report("gyro integrated over the session vs the attitude (rad)", log_rot(c_int.T @ c_end)[1], 1e-8)

    # 5. Double-integrating C f - g reproduces the sensor path
    worst = 0.0
    for s in strokes[:3]:
        t0 = s["turn_before"]["start_s"] if s["turn_before"] else s["t0"]
        tg, p, st = double_integrate(motion, t0 - 0.2, s["t1"] + 0.2, 2e-5)
        true_p = motion.state(tg)["sensor_p"]
        worst = max(worst, float(np.abs(p - true_p).max()) * 100)
    report("double-integrated C f - g vs the sensor path (cm), 3 strokes", worst, 1e-6)

    # 6. Turns about the tip: the integrated sensor path plus C r stays on the still tip
    tr = tip_turns[0]
    tg, p, st = double_integrate(motion, tr["start_s"] - 0.1, tr["end_s"] + 0.1, 2e-5)
    c = motion.state(tg)["c"]
    tip = p + np.einsum("nij,j->ni", c, motion.r)
    moved = float(np.max(np.linalg.norm(p - p[0], axis=1)) * 100)
    report("turn of %.0f deg about the tip: the tip from the integrated path (cm)" % tr["angle_deg"],
           float(np.max(np.linalg.norm(tip - tip[0], axis=1)) * 100), 1e-6)
    report("... while the sensor moves (cm, must exceed 2)", 0.0 if moved > 2 else 1.0, 0.5)

    # 7. Strokes: the truth's length is the tip's displacement; the polygon closes
    lengths = [np.linalg.norm(s["d"]) * 100 for s in strokes]
    report("polygon sides within 2-5 cm (cm outside)", max(0.0, 2 - min(lengths), max(lengths) - 5), 0.0)
    end = motion.state(np.array([chor.t]))["tip_p"][0]
    report("polygon closes: tip at the end (cm)", float(np.linalg.norm(end) * 100), 1e-12)

    # 8. Device: without noise and quantisation the inverse gives the true readings back
    ideal = Device(np.random.default_rng(9), SETS["imu-ideal"])
    tt = np.arange(0, 3.0, 1 / FS)
    f, w, _ = motion.readings(tt + strokes[0]["t0"] - 1)
    acc, gyr, bias, _ = ideal.read(np.random.default_rng(1), f, w, tt)
    f_back = (acc - ideal.accel_bias) @ np.linalg.inv(ideal.accel_matrix).T
    w_back = (gyr - ideal.gyro_bias) / ideal.gyro_scale
    report("ideal device: S^-1 (raw - b) and (gyro - b)/scale give back f and w",
           float(max(np.abs(f_back - f).max(), np.abs(w_back - w).max() * 1e-3)), 1e-13)
    qd = Device(np.random.default_rng(9), dict(SETS["imu-pointer"], accel_noise_mg=(0, 0), gyro_noise_dps=(0, 0)))
    acc, gyr, _, clipped = qd.read(np.random.default_rng(1), np.array([[0, 0, 5.0], [0, 0, 1.0]]),
                                   np.array([[600.0, 0, 0], [10, 0, 0]]), np.array([0.0, 0.005]))
    report("16-bit: accel on the 1/8192 g grid, clipped at 4 g; gyro clipped at 500 dps",
           float(np.abs(acc * 8192 - np.rint(acc * 8192)).max() + abs(acc[0, 2] - 32767 / 8192)
                 + abs(gyr[0, 0] - 32767 / 65.536) + abs(sum(clipped) - 2)), 1e-9)

    # 9. Calibration and pivot recordings
    chor_c, poses = calibration_motion(np.random.default_rng(4), device)
    mc = chor_c.motion()
    worst = 0.0
    for pz in poses:
        f, w, _ = mc.readings(np.linspace(pz["start_s"], pz["end_s"], 50))
        worst = max(worst, float(np.abs(f - np.array(pz["up_body"])).max() + np.abs(w).max()))
    report("calibration poses: still, f = the pose's up vector (g)", worst, 1e-13)
    axis_err = max(math.degrees(math.acos(min(1.0, np.max(np.abs(np.array(p["up_body"])))))) for p in poses[:6])
    free_min = min(math.degrees(math.acos(min(1.0, np.max(np.abs(np.array(p["up_body"])))))) for p in poses[6:])
    report("calibration: axis poses within 2 deg of their axis (deg over)", max(0.0, axis_err - 2), 0.0)
    report("calibration: free poses over 20 deg from every axis (deg under)", max(0.0, 20 - free_min), 0.0)
    pm, pend, info = pivot_motion(np.random.default_rng(5), device)
    st = pm.state(np.linspace(0, pend, 5001))
    report("pivot: the tip stays in the divot (cm)", float(np.abs(st["tip_p"]).max() * 100), 1e-15)
    tg, p, st = double_integrate(pm, 0.0, pend, 2e-5)
    tip = p + np.einsum("nij,j->ni", pm.state(tg)["c"], pm.r)
    report("pivot: tip from the double-integrated sensor path (cm)", float(np.abs(tip).max() * 100), 1e-6)
    # 10. The files: a strapdown on a written noise-free session reproduces the truth
    with tempfile.TemporaryDirectory() as tmp:
        generate_session(tmp, "imu-ideal", SETS["imu-ideal"], 77, 0)
        worst_d, worst_q = check_files(tmp)
    report("files: strapdown on session.csv (true device) vs truth displacements (cm)", worst_d, 1e-3)
    report("files: ... vs truth end orientations (deg)", worst_q, 1e-3)
    print("self-check:", "all ok" if ok else "FAILED")
    return ok


def read_recording(path):
    """A written recording back: t (s), accelerometer (g), gyro (dps), button (or None)."""
    with open(path, encoding="utf-8") as f:
        lines = [ln for ln in f.read().splitlines() if ln and not ln.startswith("#")]
    names = lines[0].split(",")
    data = np.array([[float(x) for x in ln.split(",")] for ln in lines[1:]])
    col = {n: k for k, n in enumerate(names)}
    return (data[:, col["t_s"]], data[:, [col["ax_g"], col["ay_g"], col["az_g"]]],
            data[:, [col["gx_dps"], col["gy_dps"], col["gz_dps"]]],
            data[:, col["button"]].astype(int) if "button" in col else None)


def check_files(sdir):
    """Strapdown on a written session with the device's true errors removed: per stroke the tip's
    displacement (sensor path + C r, from the rest before to the rest after) and the end attitude,
    against truth.json. Meaningful on noise-free sets (imu-ideal); returns the worst errors."""
    with open(os.path.join(sdir, "truth.json"), encoding="utf-8") as f:
        truth = json.load(f)
    dev = truth["device"]
    t, acc, gyr, button = read_recording(os.path.join(sdir, "session.csv"))
    f_b = (acc - dev["accel_bias_g"]) @ np.linalg.inv(np.array(dev["accel_sensor_matrix"])).T
    w = (gyr - dev["gyro_bias_dps"]) / np.array(dev["gyro_scale"]) * DEG
    lever = np.array(dev["tip_offset_cm"]) / 100.0
    q = np.array(truth["reference_orientation"])
    a_, b_, c_, d_ = q
    c = np.array([[1 - 2 * (c_ * c_ + d_ * d_), 2 * (b_ * c_ - a_ * d_), 2 * (b_ * d_ + a_ * c_)],
                  [2 * (b_ * c_ + a_ * d_), 1 - 2 * (b_ * b_ + d_ * d_), 2 * (c_ * d_ - a_ * b_)],
                  [2 * (b_ * d_ - a_ * c_), 2 * (c_ * d_ + a_ * b_), 1 - 2 * (b_ * b_ + c_ * c_)]])
    cs = [c]
    for k in range(t.shape[0] - 1):     # rotation vector with the coning term, per sample interval
        dt = t[k + 1] - t[k]
        phi = (w[k] + w[k + 1]) / 2 * dt + np.cross(w[k], w[k + 1]) * dt * dt / 12
        c = c @ exp_vec(phi)
        cs.append(c)
    cs = np.array(cs)
    a_n = np.einsum("nij,nj->ni", cs, f_b) * G - G * Z_UP
    worst_d = worst_q = 0.0
    for s in truth["strokes"]:
        k0 = int(np.searchsorted(t, s["motion_start_s"] - 0.3))
        k1 = int(np.searchsorted(t, s["motion_end_s"] + 0.3))
        h = np.diff(t[k0:k1 + 1])[:, None]
        v = np.vstack([np.zeros(3), np.cumsum((a_n[k0 + 1:k1 + 1] + a_n[k0:k1]) * h / 2, axis=0)])
        dp = np.sum((v[1:] + v[:-1]) * h / 2, axis=0)
        tip = (dp + (cs[k1] - cs[k0]) @ lever) * 100.0
        worst_d = max(worst_d, float(np.abs(tip - s["displacement_cm"]).max()))
        qe = quat_wxyz(cs[k1])
        worst_q = max(worst_q, 2 * math.degrees(math.acos(min(1.0, abs(float(qe @ np.array(s["orientation_end"])))))))
    return worst_d, worst_q


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", help="output directory (one directory per set inside it unless --flat)")
    ap.add_argument("--set", action="append", help="set name (repeatable; 'all' for every set)")
    ap.add_argument("--n", type=int, default=BASE["sessions"], help="sessions (devices) per set (default 20)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--flat", action="store_true", help="write the set straight into --out")
    ap.add_argument("--list", action="store_true", help="list the sets")
    ap.add_argument("--self-check", action="store_true", help="verify the physics and exit")
    ap.add_argument("--check-files", metavar="SET_DIR",
                    help="strapdown with the true device on every written session against its truth "
                         "(meaningful on imu-ideal) and exit")
    args = ap.parse_args()
    if args.check_files:
        worst = [check_files(d) for d in sorted(glob.glob(os.path.join(args.check_files, "session_*")))]
        if not worst:
            ap.error("no session_* in %s" % args.check_files)
        print("%d sessions: worst tip displacement error %.2e cm, worst end orientation error %.2e deg"
              % (len(worst), max(w[0] for w in worst), max(w[1] for w in worst)))
        return 0
    if args.list:
        for name, cfg in SETS.items():
            print("%-18s %s" % (name, cfg["description"]))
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
        strokes = generate_set(d, name, args.n, args.seed)
        print("%s: %d sessions, %d strokes -> %s" % (name, args.n, strokes, d))
    return 0


if __name__ == "__main__":
    sys.exit(main())
