#!/usr/bin/env python3
"""accelnav's `improved` pipeline as a vectorised numpy/pandas script.

The reference against which bench_speed.sh times `accelnav-cli process`, and an
independent check of it: the same work, written from docs/pipeline.md the way a numpy
user would write it. The whole session is read with pandas and calibrated with one
matrix product (the full 3×3 model when the calibration has it); one count of the
sensor is learnt from the raw steps; the button edges come from np.diff; a window next
to a neighbouring stroke is trimmed; then each window is processed with whole-array
operations:

- the 21-tap Hamming FIR (10 Hz) by np.convolve with the edge samples repeated;
- the motion found near the button (refineMotionBounds): departures from the still
  models of the two reference rests, in two tries (a short and a long moving average),
  with the widened button window as the fallback;
- the rest levels (fitRestLevels): a line through both rests against two levels with a
  shared, ridge-damped drift, weighed by ΔIC;
- the turn between the levels spread over the stroke by the blend of a linear share
  and the progress of a first pass (turnShare), in two passes;
- the reading minus the still reading, rotated to the navigation frame
  (removeRestLevels), trapezoid integration by np.cumsum and the constant ZVC of seed
  eq. 3.19;
- the error model of seed ch. 5 with the terms of the rest levels (noise, turn path,
  rest-level bias, segmentation, resolution, quantisation), and the warnings.

Where docs/pipeline.md leaves a detail open or reads otherwise, this script does what
accelnav-cli does (stroke by stroke within the CLI's 4 decimals): the still models of
the reference rests are the full rest-level fit (line against levels, σ_s = 0.008 g/s),
with times k/rate; the search range and the widened window never shrink into the
button window; RSS_levels includes the ridge's penalty; one count is the coarsest axis's
(smallest raw step × that axis's gain, over the axes that step); the integrators start
from rest (x₋₁ = y₋₁ = 0) and the progress is that of the displacement since the first
sample; T_m runs from the motion's first sample to the last one detected (the leading
pad in, the trailing one out); |T_h| is the turn's part perpendicular to the level
before; the resolution term divides by 10/√3.

    process_numpy.py SESSION.csv [--calibration CAL.json] [--json | --csv] [-o OUT]
                     [--timing]
    process_numpy.py --compare NUMPY.json CLI.json [--tolerance-cm 1e-3]

--compare prints how far the per-stroke figures of two result files differ.
"""

import argparse
import json
import math
import sys
import time

import numpy as np
import pandas as pd

STANDARD_GRAVITY_MS2 = 9.80665  # docs/pipeline.md §1

# The `improved` preset (docs/pipeline.md) and the defaults it keeps.
FIR_ORDER = 20
FIR_CUTOFF_HZ = 10.0
REST_BEFORE_S = 1.5        # the segmenter's window before a press
REST_AFTER_S = 1.0         # and after a release
MIN_STROKE_S = 0.05
MAX_STROKE_S = 20.0
TRIM_AFTER_RELEASE_S = 0.2   # dropped from a window that begins at the previous release
TRIM_BEFORE_PRESS_S = 0.4    # dropped from a window closed by the next press
SEARCH_BEFORE_S = 0.6
SEARCH_AFTER_S = 0.3
MIN_REST_S = 0.15
REST_USE_S = 0.6
THRESHOLD_SIGMA = 3.0
DEFAULT_COUNT_G = 1.0 / 64.0   # one count until the data show one
MIN_FLOOR_G = 0.005
SMOOTHING_SHORT_S = 0.05   # half-widths of the two tries
SMOOTHING_LONG_S = 0.15
LONG_FLOOR_FRACTION = 0.4
EDGE_FRACTION = 0.9
PADDING_S = 0.05
WIDEN_BEFORE_S = 0.4
WIDEN_AFTER_S = 0.2
LEVEL_NOISE_G = 0.006          # σ_n of the rest levels
LEVEL_DRIFT_PRIOR_G_S = 0.008  # σ_s of the rest levels
TURN_BLEND = 0.5
SEGMENTATION_SIGMA_S = 0.015
DEFAULT_RANGE_G = 2.0
COUNTS_PER_G = 64.0            # the saturation margin of the ZSTAR3 format
MOVED_DURING_REST_G = 0.03
LARGE_TILT_CHANGE_DEG = 5.0
VISIBLE_PEAK_COUNTS = 1.5


def samples_for(seconds, rate_hz):
    # C++-style rounding, halves away from zero; Python's round() would not.
    return int(math.floor(max(0.0, seconds * rate_hz) + 0.5))


def read_metadata(path):
    """The leading '# key: value' lines."""
    meta = {}
    with open(path, "r", encoding="utf-8") as f:
        for line in f:
            if not line.startswith("#"):
                break
            key, _, value = line[1:].partition(":")
            meta[key.strip()] = value.strip()
    return meta


def read_session(path):
    meta = read_metadata(path)
    frame = pd.read_csv(path, comment="#", engine="c")
    for column in ("t_s", "ax_g", "ay_g", "az_g"):
        if column not in frame.columns:
            raise ValueError(f"{path}: missing column {column}")
    t = frame["t_s"].to_numpy(dtype=np.float64)
    raw = frame[["ax_g", "ay_g", "az_g"]].to_numpy(dtype=np.float64)
    if "button" in frame.columns:
        button = frame["button"].to_numpy(dtype=np.int8) != 0
    else:
        button = np.zeros(len(t), dtype=bool)
    if not (np.isfinite(t).all() and np.isfinite(raw).all()):
        raise ValueError(f"{path}: a time or acceleration is not a finite number")
    if len(t) > 1 and (np.diff(t) < 0).any():
        raise ValueError(f"{path}: time decreases")
    if "sample_rate_hz" in meta:
        rate_hz = float(meta["sample_rate_hz"])
    else:   # as the reader does: the median step of the first samples
        steps = np.diff(t[:256])
        rate_hz = 1.0 / float(np.median(steps[steps > 0]))
    range_g = float(meta.get("range_g", DEFAULT_RANGE_G))
    return t, raw, button, rate_hz, range_g


def calibrate(raw, path):
    """corrected = M·(raw − bias) (full) or (raw − bias)/scale (six-position), all samples
    at once; also each raw axis's gain (1/scale, or the matrix's diagonal)."""
    if path is None:
        return raw, np.ones(3)
    with open(path, "r", encoding="utf-8") as f:
        cal = json.load(f)
    bias = np.asarray(cal.get("bias_g", [0.0, 0.0, 0.0]), dtype=np.float64)
    if cal.get("model") == "full":
        matrix = np.asarray(cal["matrix"], dtype=np.float64)
        return (raw - bias) @ matrix.T, np.abs(np.diag(matrix))
    scale = np.asarray(cal.get("scale", [1.0, 1.0, 1.0]), dtype=np.float64)
    return (raw - bias) / scale, 1.0 / np.abs(scale)


def count_of(raw, gains):
    """One count in g, learnt from the data: the smallest step between consecutive raw
    readings of each axis through that axis's calibration gain, the coarsest of the axes
    that step at all; 1/64 g when none does."""
    if len(raw) < 2:
        return DEFAULT_COUNT_G
    steps = np.abs(np.diff(raw, axis=0))
    steps[steps <= 1e-12] = np.inf
    per_axis = steps.min(axis=0) * gains
    per_axis = per_axis[np.isfinite(per_axis)]
    return float(per_axis.max()) if len(per_axis) else DEFAULT_COUNT_G


def fir_design(order, cutoff_hz, rate_hz):
    """Windowed sinc with a Hamming window, unit DC gain (fir_filter)."""
    n = np.arange(order + 1, dtype=np.float64)
    m = n - order / 2.0
    fc = cutoff_hz / rate_hz
    with np.errstate(invalid="ignore", divide="ignore"):
        sinc = np.where(m == 0.0, 2.0 * fc, np.sin(2.0 * np.pi * fc * m) / (np.pi * m))
    window = 0.54 - 0.46 * np.cos(2.0 * np.pi * n / order)
    taps = sinc * window
    return taps / taps.sum()


def fir_zero_delay(x, taps):
    """Delay-compensated output with the edge samples repeated (filterZeroDelay)."""
    half = len(taps) // 2
    padded = np.concatenate((np.repeat(x[:1], half, axis=0), x, np.repeat(x[-1:], half, axis=0))).T
    return np.stack([np.convolve(padded[i], taps, mode="valid") for i in range(3)], axis=1)


def stroke_windows(button, n_total, rate_hz):
    """The stroke windows from the button edges: (start, press, release, end, end_of_data,
    after_previous, before_next) in session indices. A window reaches REST_BEFORE_S
    before its press, but never back before the previous stroke's release
    (after_previous: it begins there), and REST_AFTER_S after its release, but never
    past the next stroke's press (before_next: that press closed it)."""
    max_before = samples_for(REST_BEFORE_S, rate_hz)
    max_after = samples_for(REST_AFTER_S, rate_hz)
    edges = np.diff(button.astype(np.int8), prepend=np.int8(0))
    presses = np.flatnonzero(edges == 1)
    releases = np.flatnonzero(edges == -1)
    windows = []
    floor = 0            # no window reaches back before this sample
    floor_is_release = False
    pending = None       # (start, press, release, after_previous) waiting for its rest after
    for i, press in enumerate(presses):
        press = int(press)
        release = int(releases[i]) if i < len(releases) else None
        if pending is not None:
            # A press closes the previous window, complete or not.
            start, p, r, after_previous = pending
            windows.append((start, p, r, min(r + max_after, press), False, after_previous,
                            press < r + max_after))
            floor, floor_is_release = r, True
            pending = None
        # A stroke longer than MAX_STROKE_S is dropped and, if the button is still
        # held, the next sample starts a new one with an empty history.
        limit = MAX_STROKE_S * rate_hz
        end_of_stroke = release if release is not None else n_total
        while end_of_stroke - press - 1 > limit:
            press = press + int(math.floor(limit)) + 2
            floor, floor_is_release = press, False
        if press >= end_of_stroke:
            continue
        start = max(floor, press - max_before)
        after_previous = floor_is_release and start == floor
        if release is None:
            windows.append((start, press, n_total, n_total, True, after_previous, False))
            break
        if release - press < MIN_STROKE_S * rate_hz:
            continue   # a bounce of the switch
        pending = (start, press, release, after_previous)
    if pending is not None:
        start, p, r, after_previous = pending
        windows.append((start, p, r, min(r + max_after, n_total), r + max_after > n_total,
                        after_previous, False))
    return windows


def trim_window(window, rate_hz):
    """Next to a neighbouring stroke the window loses its first TRIM_AFTER_RELEASE_S (at
    most half of what precedes the press) or its last TRIM_BEFORE_PRESS_S (at most half
    of what follows the release)."""
    start, press, release, end, end_of_data, after_previous, before_next = window
    if after_previous:
        start += min(samples_for(TRIM_AFTER_RELEASE_S, rate_hz), (press - start) // 2)
    if before_next:
        end -= min(samples_for(TRIM_BEFORE_PRESS_S, rate_hz), (end - release) // 2)
    return start, press, release, end, end_of_data


def fit_rest_levels(t_b, a_b, t_a, a_a, t1, t2):
    """fitRestLevels: least squares over the three axes at once of two models of the
    still reading, weighed by ΔIC,
      line:   a = L + s·(t − t1) through both rests,
      levels: a = L_b + s·(t − t1) on the rest before, L_a + s·(t − t2) on the rest after,
              with the ridge (σ_n/σ_s)² on the s-s entry of the normal equations (its
              residual sum of squares counts that penalty, ridge·|s|², too).
    Returns the level before (at t1), the level after (at t2) and the drift; with one
    rest empty, the other's mean is both levels and the drift is zero. Both models are
    solved in closed form about each rest's mean."""
    if len(a_b) == 0 or len(a_a) == 0:
        rest = a_b if len(a_b) else a_a
        mean = rest.mean(axis=0) if len(rest) else np.array([0.0, 0.0, 1.0])
        return mean, mean.copy(), np.zeros(3)
    ridge = (LEVEL_NOISE_G / LEVEL_DRIFT_PRIOR_G_S) ** 2
    x_b, x_a = t_b - t1, t_a - t2
    mx_b, mx_a = x_b.sum() / len(x_b), x_a.sum() / len(x_a)
    ma_b, ma_a = a_b.sum(axis=0) / len(a_b), a_a.sum(axis=0) / len(a_a)
    dx_b, dx_a = x_b - mx_b, x_a - mx_a
    da_b, da_a = a_b - ma_b, a_a - ma_a
    sxx = float(dx_b @ dx_b + dx_a @ dx_a)
    sxy = dx_b @ da_b + dx_a @ da_a
    slope = sxy / (sxx + ridge)
    level_b, level_a = ma_b - slope * mx_b, ma_a - slope * mx_a
    rss_levels = float(((da_b - dx_b[:, None] * slope) ** 2).sum() + ((da_a - dx_a[:, None] * slope) ** 2).sum()
                       + ridge * (slope @ slope))
    # The line: one level, with x measured from t1 on both rests.
    x = np.concatenate((x_b, t_a - t1))
    a = np.concatenate((a_b, a_a))
    mx, ma = x.sum() / len(x), a.sum(axis=0) / len(a)
    dx, da = x - mx, a - ma
    lxx = float(dx @ dx)
    slope_line = dx @ da / lxx if lxx > 1e-12 else np.zeros(3)
    level = ma - slope_line * mx
    rss_line = float(((da - dx[:, None] * slope_line) ** 2).sum())
    n = 3.0 * len(a)
    eps = 1e-12 * n
    delta_ic = n * math.log((rss_line + eps) / (rss_levels + eps)) - 3.0 * 3.0
    w = 1.0 / (1.0 + math.exp(min(700.0, -0.5 * delta_ic)))
    before = w * level_b + (1.0 - w) * level
    after = w * level_a + (1.0 - w) * (level + slope_line * (t2 - t1))
    drift = w * slope + (1.0 - w) * slope_line
    return before, after, drift


def moving_norm(x, h):
    """|centred moving average of half-width h| of the rows of x, truncated at the ends."""
    n = len(x)
    c = np.zeros((n + 1, 3))
    np.cumsum(x, axis=0, out=c[1:])
    k = np.arange(n)
    lo = np.maximum(k - h, 0)
    hi = np.minimum(k + h + 1, n)
    mean = (c[hi] - c[lo]) / (hi - lo)[:, None]
    return np.sqrt(np.einsum("ij,ij->i", mean, mean))


def upper_median(values):
    return float(np.partition(values, len(values) // 2)[len(values) // 2])


def find_motion(f, press, release, rate_hz, count_g):
    """refineMotionBounds on the low-passed window f (g): (motion, detected) as (begin,
    end) index pairs (the motion with its pad, the span detected), or None when no
    plausible motion is found."""
    n = len(f)
    min_rest = samples_for(MIN_REST_S, rate_hz)
    rest_use = samples_for(REST_USE_S, rate_hz)
    # Shrunk to leave MIN_REST_S of window on each side, but never into the button window.
    search_begin = max(press - samples_for(SEARCH_BEFORE_S, rate_hz), min(min_rest, press))
    search_end = min(release + samples_for(SEARCH_AFTER_S, rate_hz), n - min(min_rest, n - release))
    if search_end <= search_begin:
        return None
    ref_before = (max(0, search_begin - rest_use), search_begin)
    ref_after = (search_end, min(n, search_end + rest_use))
    if ref_before[1] - ref_before[0] < min_rest:
        ref_before = (search_begin, search_begin)   # too short to be used
    if ref_after[1] - ref_after[0] < min_rest:
        ref_after = (search_end, search_end)
    if ref_before[0] == ref_before[1] and ref_after[0] == ref_after[1]:
        return None

    # The still models: the rest levels of the two reference rests (fitRestLevels, with
    # its comparison of the line and the levels), times k/rate from the window's start.
    ts = np.arange(n, dtype=np.float64) / rate_hz
    t1, t2 = ts[search_begin], ts[search_end - 1]
    level_b, level_a, drift = fit_rest_levels(ts[ref_before[0]:ref_before[1]], f[ref_before[0]:ref_before[1]],
                                              ts[ref_after[0]:ref_after[1]], f[ref_after[0]:ref_after[1]], t1, t2)
    off_before = f - (level_b + (ts - t1)[:, None] * drift)
    off_after = f - (level_a + (ts - t2)[:, None] * drift)

    floor = max(count_g, MIN_FLOOR_G)
    tries = ((samples_for(SMOOTHING_SHORT_S, rate_hz), floor),
             (samples_for(SMOOTHING_LONG_S, rate_hz), LONG_FLOOR_FRACTION * floor))
    for h, floor in tries:
        d_b = moving_norm(off_before, h)
        d_a = moving_norm(off_after, h)
        quiet = np.concatenate((d_b[ref_before[0]:ref_before[1]], d_a[ref_after[0]:ref_after[1]]))
        threshold = max(THRESHOLD_SIGMA * upper_median(quiet), floor)
        above_b = np.flatnonzero(d_b[search_begin:search_end] > threshold)
        above_a = np.flatnonzero(d_a[search_begin:search_end] > threshold)
        if len(above_b) == 0 or len(above_a) == 0:
            continue
        first = search_begin + int(above_b[0])
        last = search_begin + int(above_a[-1])
        if last < first:
            continue
        # Walk out while the departure stays above EDGE_FRACTION of the threshold.
        low = EDGE_FRACTION * threshold
        still = np.flatnonzero(d_b[search_begin:first] <= low)
        first = search_begin + int(still[-1]) + 1 if len(still) else search_begin
        still = np.flatnonzero(d_a[last + 1:search_end] <= low)
        last = last + int(still[0]) if len(still) else search_end - 1
        if last - first + 1 < 0.5 * (release - press):
            continue   # a glimpse of a faint stroke, not the stroke
        pad = samples_for(PADDING_S, rate_hz)
        return (max(0, first - pad), min(n, last + 1 + pad)), (first, last + 1)
    return None


def trapezoid(x, dt):
    """y_k = y_{k−1} + T/2·(x_k + x_{k−1}) from rest (x_{−1} = y_{−1} = 0)."""
    return dt * np.cumsum(x, axis=0) - 0.5 * dt * x


def rest_noise_axis(a):
    """The RMS deviation per axis of the samples a about their mean (g)."""
    if len(a) < 2:
        return 0.0
    return math.sqrt(float(((a - a.mean(axis=0)) ** 2).sum()) / (3.0 * (len(a) - 1)))


def max_deviation(a):
    if len(a) == 0:
        return 0.0
    return float(np.linalg.norm(a - a.mean(axis=0), axis=1).max())


def tilt_of(gravity):
    """Roll and pitch (seed eqs. 5.15–5.16) of still readings, one per row."""
    return (np.arctan2(gravity[:, 1], gravity[:, 2]),
            np.arctan2(-gravity[:, 0], np.hypot(gravity[:, 1], gravity[:, 2])))


def navigate(f, gravity, dt):
    """removeRestLevels, integration and ZVC over the motion: a_n = g·C_b^n(φ, θ, 0)·(f − g(t))
    (seed eq. 2.18 with yaw 0, the tilt that of g(t)), the eq. 3.19 constant taken out.
    Returns the position (m) and the compensated acceleration (m/s²)."""
    roll, pitch = tilt_of(gravity)
    sr, cr, sp, cp = np.sin(roll), np.cos(roll), np.sin(pitch), np.cos(pitch)
    x = f - gravity
    nav = STANDARD_GRAVITY_MS2 * np.stack((cp * x[:, 0] + sr * sp * x[:, 1] + cr * sp * x[:, 2],
                                           cr * x[:, 1] - sr * x[:, 2],
                                           -sp * x[:, 0] + sr * cp * x[:, 1] + cr * cp * x[:, 2]), axis=1)
    velocity = trapezoid(nav, dt)
    nav -= (velocity[-1] - velocity[0]) / ((len(nav) - 1) * dt)
    velocity = trapezoid(nav, dt)
    return trapezoid(velocity, dt), nav


def estimate_stroke(index, t, body, taps, window, rate_hz, range_g, count_g):
    start, press_abs, release_abs, end, end_of_data = trim_window(window, rate_hz)
    tw = t[start:end]
    bw = body[start:end]
    n = len(tw)
    press = press_abs - start
    release = release_abs - start
    result = {"index": index, "start_s": 0.0, "end_s": 0.0, "duration_s": 0.0, "distance_cm": 0.0,
              "displacement_cm": [0.0, 0.0, 0.0], "path_length_cm": 0.0, "uncertainty_cm": 0.0,
              "tilt_change_deg": 0.0, "warnings": []}
    warnings = result["warnings"]
    if n < 2:
        warnings.append("short-rest-window")
        return result
    g = STANDARD_GRAVITY_MS2
    dt = 1.0 / rate_hz
    min_rest = samples_for(MIN_REST_S, rate_hz)
    rest_use = samples_for(REST_USE_S, rate_hz)

    f = fir_zero_delay(bw, taps)
    found = find_motion(f, min(press, n), min(max(release, press), n), rate_hz, count_g)
    if found is None:
        # The widened button window, kept MIN_REST_S inside the window's ends (but, as
        # the search range, never inside the button window).
        warnings += ["refinement-failed", "button-window"]
        press_c, release_c = min(press, n), min(max(release, press), n)
        motion = (max(press_c - samples_for(WIDEN_BEFORE_S, rate_hz), min(min_rest, press_c)),
                  min(release_c + samples_for(WIDEN_AFTER_S, rate_hz), n - min(min_rest, n - release_c)))
        # The turn's linear share keeps to the button, the best guess of when the hand moved.
        detected = (press_c, max(release_c, press_c + 1))
        motion_end = motion[1]
    else:
        motion, detected = found
        motion_end = detected[1]
    m = motion[1] - motion[0]
    if m < 2:
        warnings.append("short-rest-window")
        return result
    rest_before = (max(0, motion[0] - rest_use), motion[0])
    rest_after = (motion[1], min(n, motion[1] + rest_use))

    # The rest levels, from the readings before the low-pass, and the turn between them.
    t1, t2 = float(tw[motion[0]]), float(tw[motion[1] - 1])
    level_before, level_after, drift = fit_rest_levels(
        tw[rest_before[0]:rest_before[1]], bw[rest_before[0]:rest_before[1]],
        tw[rest_after[0]:rest_after[1]], bw[rest_after[0]:rest_after[1]], t1, t2)
    turn = level_after - level_before - drift * (t2 - t1)
    tm = tw[motion[0]:motion[1]]
    fm = f[motion[0]:motion[1]]
    still = level_before + (tm - t1)[:, None] * drift

    # turnShare: linear in time over the detected motion, blended with the progress of
    # a first pass (its position projected on its end point, clamped, non-decreasing).
    t_first, t_last = float(tw[detected[0]]), float(tw[detected[1] - 1])
    if t_last > t_first:
        linear = np.clip((tm - t_first) / (t_last - t_first), 0.0, 1.0)
    else:
        linear = (tm >= t_first).astype(np.float64)
    position, _ = navigate(fm, still + linear[:, None] * turn, dt)
    path = position - position[0]          # the displacement since the first sample
    end_sq = float(path[-1] @ path[-1])
    if end_sq > 0.0:
        progress = np.maximum.accumulate(np.clip(path @ path[-1] / end_sq, 0.0, 1.0))
    else:
        progress = linear
    share = (1.0 - TURN_BLEND) * linear + TURN_BLEND * progress
    gravity = still + share[:, None] * turn
    position, compensated = navigate(fm, gravity, dt)

    roll, pitch = tilt_of(gravity[[0, -1]])
    roll_start, pitch_start, roll_end, pitch_end = float(roll[0]), float(pitch[0]), float(roll[1]), float(pitch[1])
    unit = gravity[[0, -1]] / np.linalg.norm(gravity[[0, -1]], axis=1)[:, None]
    tilt_change = math.acos(min(1.0, max(-1.0, float(unit[0] @ unit[1]))))

    displacement = position[-1]
    distance_m = float(np.linalg.norm(displacement))
    path_length_m = float(np.linalg.norm(np.diff(position, axis=0), axis=1).sum())
    peak_accel = float(np.linalg.norm(compensated, axis=1).max())
    button_start_s = float(tw[min(press, n - 1)])
    button_end_s = float(tw[min(max(release, 1), n) - 1])

    # Warnings.
    size_before = rest_before[1] - rest_before[0]
    size_after = rest_after[1] - rest_after[0]
    if size_before < MIN_REST_S * rate_hz or size_after < MIN_REST_S * rate_hz:
        warnings.append("short-rest-window")
    if (max_deviation(f[rest_before[0]:rest_before[1]]) > MOVED_DURING_REST_G
            or max_deviation(f[rest_after[0]:rest_after[1]]) > MOVED_DURING_REST_G):
        warnings.append("moved-during-rest")
    if (np.abs(bw[motion[0]:motion[1]]) >= range_g - 1.0 / COUNTS_PER_G).any():
        warnings.append("saturation")
    if (np.diff(tw) > 1.5 * dt).any():
        warnings.append("dropped-samples")
    if math.degrees(tilt_change) > LARGE_TILT_CHANGE_DEG:
        warnings.append("large-tilt-change")
    if end_of_data and size_after < MIN_REST_S * rate_hz:
        warnings.append("truncated-by-end-of-data")

    # Uncertainty (estimateUncertainty, seed ch. 5), 1σ terms in cm.
    duration = (m - 1) * dt                                  # T, the integrated duration
    t_motion = max((motion_end - 1 - motion[0]) * dt, dt)    # T_m, padded start to last sample
    sigma = g * max(rest_noise_axis(bw[rest_before[0]:rest_before[1]]),
                    rest_noise_axis(bw[rest_after[0]:rest_after[1]]))
    q = g * count_g
    noise_cm = 100.0 * sigma * math.sqrt(dt * duration ** 3 / 12.0)
    up = level_before / np.linalg.norm(level_before)         # the vertical at the start
    turn_h = g * float(np.linalg.norm(turn - (turn @ up) * up))
    tilt_cm = 100.0 * turn_h * duration ** 2 / 42.0 * max(TURN_BLEND, 1.0 - TURN_BLEND)
    if found is None:
        # No motion found: the reading may have changed anywhere in the window.
        change = level_after - level_before
        change_h = g * float(np.linalg.norm(change - (change @ up) * up))
        tilt_cm = max(tilt_cm, 100.0 * change_h * duration ** 2 / 12.0)
    rest_samples = min(size_before, size_after)
    rest_mean_sigma = sigma / math.sqrt(rest_samples / 2.0) if rest_samples > 0 else sigma
    bias_cm = 100.0 * rest_mean_sigma * duration ** 2 / 6.0
    ratio = SEGMENTATION_SIGMA_S / t_motion
    segmentation_cm = 100.0 * math.sqrt(2.0) * 15.0 * distance_m * ratio * ratio
    resolution_cm = 0.0
    if peak_accel < VISIBLE_PEAK_COUNTS * q:
        longer = max(t_motion, button_end_s - button_start_s)
        resolution_cm = 100.0 * q * longer * longer / (10.0 / math.sqrt(3.0))
        warnings.append("below-resolution")
    sigma_q2 = max(0.0, sigma * sigma - q * q / 12.0)
    level_bias = q / (math.pi * math.sqrt(2.0)) * math.exp(-2.0 * math.pi ** 2 * sigma_q2 / (q * q))
    quantisation_cm = 100.0 * math.sqrt(2.0) * level_bias * duration ** 2 / 12.0
    terms = {"noise": noise_cm, "tilt": tilt_cm, "bias": bias_cm, "segmentation": segmentation_cm,
             "resolution": resolution_cm, "quantisation": quantisation_cm}
    uncertainty_cm = math.sqrt(sum(v * v for v in terms.values()))

    result.update({
        "start_s": t1, "end_s": t2, "duration_s": t2 - t1,
        "distance_cm": distance_m * 100.0, "displacement_cm": (displacement * 100.0).tolist(),
        "path_length_cm": path_length_m * 100.0, "uncertainty_cm": uncertainty_cm,
        "tilt_change_deg": math.degrees(tilt_change),
        "button_start_s": button_start_s, "button_end_s": button_end_s, "peak_accel_ms2": peak_accel,
        "roll_start_deg": math.degrees(roll_start), "pitch_start_deg": math.degrees(pitch_start),
        "roll_end_deg": math.degrees(roll_end), "pitch_end_deg": math.degrees(pitch_end),
        "uncertainty_terms_cm": terms,
    })
    return result


def process(session, calibration):
    t, raw, button, rate_hz, range_g = read_session(session)
    body, gains = calibrate(raw, calibration)
    count_g = count_of(raw, gains)
    taps = fir_design(FIR_ORDER, FIR_CUTOFF_HZ, rate_hz)
    windows = stroke_windows(button, len(t), rate_hz)
    strokes = [estimate_stroke(i, t, body, taps, w, rate_hz, range_g, count_g) for i, w in enumerate(windows)]
    return rate_hz, strokes


def write_results(rate_hz, strokes, fmt, out):
    if fmt == "json":
        json.dump({"format": "accelnav-result", "version": 1, "preset": "improved", "sample_rate_hz": rate_hz,
                   "strokes": strokes, "warnings": []}, out, indent=1)
        out.write("\n")
        return
    out.write("index,start_s,end_s,duration_s,distance_cm,dx_cm,dy_cm,dz_cm,path_length_cm,uncertainty_cm,"
              "tilt_change_deg,warnings\n")
    for s in strokes:
        d = s["displacement_cm"]
        out.write(f"{s['index']},{s['start_s']:.6f},{s['end_s']:.6f},{s['duration_s']:.6f},{s['distance_cm']:.4f},"
                  f"{d[0]:.4f},{d[1]:.4f},{d[2]:.4f},{s['path_length_cm']:.4f},{s['uncertainty_cm']:.4f},"
                  f"{s['tilt_change_deg']:.4f},{';'.join(s['warnings'])}\n")


def compare(numpy_path, cli_path, tolerance_cm):
    """Largest per-stroke differences between two result files (the CLI writes lengths
    with 4 decimals, so 5e-5 is agreement); exit 1 beyond tolerance_cm or on a
    different stroke count."""
    with open(numpy_path, encoding="utf-8") as f:
        ours = json.load(f)["strokes"]
    with open(cli_path, encoding="utf-8") as f:
        theirs = json.load(f)["strokes"]
    print(f"strokes: numpy {len(ours)}, accelnav-cli {len(theirs)}")
    if len(ours) != len(theirs) or not ours:
        return 1
    fields = ["distance_cm", "path_length_cm", "uncertainty_cm", "tilt_change_deg", "peak_accel_ms2",
              "start_s", "end_s"]
    for field in fields:
        diff = np.abs(np.array([s[field] for s in ours]) - np.array([s[field] for s in theirs]))
        print(f"{field:>16}: max |diff| {diff.max():.3g} (stroke {int(diff.argmax())}), median {np.median(diff):.3g}")
    a = np.array([s["displacement_cm"] for s in ours])
    b = np.array([s["displacement_cm"] for s in theirs])
    print(f"{'displacement_cm':>16}: max |diff| {np.abs(a - b).max():.3g}")
    mismatched = sum(1 for x, y in zip(ours, theirs) if x["warnings"] != y["warnings"])
    print(f"{'warnings':>16}: {mismatched} strokes with different warnings")
    distance = np.array([s["distance_cm"] for s in ours])
    cli_distance = np.array([s["distance_cm"] for s in theirs])
    same = int((np.round(distance, 4) == cli_distance).sum())
    worst = float(np.abs(distance - cli_distance).max())
    print(f"distance_cm equal after rounding to the CLI's 4 decimals: {same} of {len(ours)}")
    print(f"agreement: distances within {tolerance_cm:g} cm: {'yes' if worst <= tolerance_cm else 'NO'} "
          f"(worst {worst:.2g} cm)")
    return 0 if worst <= tolerance_cm and mismatched == 0 else 1


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("session", nargs="?")
    parser.add_argument("--calibration")
    group = parser.add_mutually_exclusive_group()
    group.add_argument("--json", action="store_true")
    group.add_argument("--csv", action="store_true")
    parser.add_argument("-o", "--output")
    parser.add_argument("--timing", action="store_true", help="print the in-process time to stderr")
    parser.add_argument("--compare", nargs=2, metavar=("NUMPY_JSON", "CLI_JSON"))
    parser.add_argument("--tolerance-cm", type=float, default=1e-3, help="--compare: largest distance difference")
    args = parser.parse_args()
    if args.compare:
        return compare(*args.compare, args.tolerance_cm)
    if not args.session:
        parser.error("a session file is needed")
    began = time.perf_counter()
    try:
        rate_hz, strokes = process(args.session, args.calibration)
    except (OSError, ValueError, KeyError, pd.errors.ParserError) as e:
        print(f"process_numpy.py: {e}", file=sys.stderr)
        return 2
    fmt = "json" if args.json else "csv"
    if args.output:
        with open(args.output, "w", encoding="utf-8") as out:
            write_results(rate_hz, strokes, fmt, out)
    else:
        write_results(rate_hz, strokes, fmt, sys.stdout)
    if args.timing:
        print(f"process_numpy.py: {len(strokes)} strokes in {time.perf_counter() - began:.3f} s "
              f"(after imports)", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
