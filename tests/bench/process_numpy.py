#!/usr/bin/env python3
"""accelnav's `improved` pipeline as a vectorised numpy/pandas script.

The reference against which bench_speed.sh times `accelnav-cli process`: the same
work, written the way a numpy user would write it. The whole session is read with
pandas and calibrated with one matrix product; the button edges come from np.diff;
then each stroke window is processed with whole-array operations (the 21-tap Hamming
FIR by np.convolve with the edge samples repeated, the refined motion bounds
(segmentation.cpp), the gravity trend line (gravity_trend.cpp), the rotation to the
navigation frame, trapezoid integration by np.cumsum, the seed eq. 5.36 ZVC plus
the constant of eq. 3.19, and the error model of seed ch. 5).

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

STANDARD_GRAVITY_MS2 = 9.80665  # SPEC §3

# The `improved` preset (pipeline_settings.cpp) and the defaults it keeps.
FIR_ORDER = 20
FIR_CUTOFF_HZ = 10.0
REST_BEFORE_S = 1.5        # StrokeSegmenter: max(1.5, searchBefore + restUse)
REST_AFTER_S = 1.0         # max(1.0, searchAfter + restUse)
MIN_STROKE_S = 0.05
MAX_STROKE_S = 20.0
SEARCH_BEFORE_S = 0.6
SEARCH_AFTER_S = 0.3
THRESHOLD_SIGMA = 3.0
COUNTS_PER_G = 64.0
MIN_THRESHOLD_G = 1.0 / COUNTS_PER_G
SMOOTHING_S = 0.1
EDGE_FRACTION = 0.9
PADDING_S = 0.05
MIN_REST_S = 0.15
REST_USE_S = 0.4
ZVC_MIN_REST_SAMPLES = 8
SEGMENTATION_SIGMA_S = 0.015
DEFAULT_RANGE_G = 2.0
MOVED_DURING_REST_G = 0.03
LARGE_TILT_CHANGE_DEG = 5.0
VISIBLE_PEAK_COUNTS = 1.5


def samples_for(seconds, rate_hz):
    # C++ std::round rounds halves away from zero; Python's round() would not.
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
    """corrected = M·(raw − bias) (full) or (raw − bias)/scale (six-position), all samples at once."""
    if path is None:
        return raw
    with open(path, "r", encoding="utf-8") as f:
        cal = json.load(f)
    bias = np.asarray(cal.get("bias_g", [0.0, 0.0, 0.0]), dtype=np.float64)
    if cal.get("model") == "full":
        matrix = np.asarray(cal["matrix"], dtype=np.float64)
        return (raw - bias) @ matrix.T
    scale = np.asarray(cal.get("scale", [1.0, 1.0, 1.0]), dtype=np.float64)
    return (raw - bias) / scale


def fir_design(order, cutoff_hz, rate_hz):
    """Windowed sinc with a Hamming window, unit DC gain (fir_filter.cpp)."""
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
    padded = np.pad(x, ((half, half), (0, 0)), mode="edge")
    return np.stack([np.convolve(padded[:, i], taps, mode="valid") for i in range(3)], axis=1)


def stroke_windows(button, n_total, rate_hz):
    """The windows StrokeSegmenter emits: (start, press, release, end, end_of_data) in
    session indices, from the button edges. A press less than REST_AFTER_S after the
    previous release starts its stroke at the press, as segmentation.h documents; the
    C++ segmenter of this revision takes a stale index there and starts that stroke two
    samples late without a rest before (reported with the benchmark)."""
    max_before = samples_for(REST_BEFORE_S, rate_hz)
    max_after = samples_for(REST_AFTER_S, rate_hz)
    edges = np.diff(button.astype(np.int8), prepend=np.int8(0))
    presses = np.flatnonzero(edges == 1)
    releases = np.flatnonzero(edges == -1)
    windows = []
    floor = 0          # the segmenter's buffer never reaches back before this sample
    pending = None     # (start, press, release) of a stroke waiting for its rest after
    for i, press in enumerate(presses):
        press = int(press)
        release = int(releases[i]) if i < len(releases) else None
        if pending is not None:
            # A press closes the previous window, complete or not.
            start, p, r = pending
            windows.append((start, p, r, min(r + max_after, press), False))
            floor = r
            pending = None
        # A stroke longer than MAX_STROKE_S is dropped and, if the button is still
        # held, the next sample starts a new one with an empty history.
        limit = MAX_STROKE_S * rate_hz
        end_of_stroke = release if release is not None else n_total
        while end_of_stroke - press - 1 > limit:
            press = press + int(math.floor(limit)) + 2
            floor = press
        if press >= end_of_stroke:
            continue
        start = max(floor, press - max_before)
        if release is None:
            windows.append((start, press, n_total, n_total, True))
            break
        if release - press < MIN_STROKE_S * rate_hz:
            continue   # a bounce of the switch
        pending = (start, press, release)
    if pending is not None:
        start, p, r = pending
        windows.append((start, p, r, min(r + max_after, n_total), r + max_after > n_total))
    return windows


def refine_motion_bounds(f, press, release, rate_hz):
    """refineMotionBounds: (rest_before, motion, rest_after, still_tail, refined) as
    (begin, end) pairs in window indices."""
    n = len(f)
    press = min(press, n)
    release = min(max(release, press), n)
    fallback = ((0, press), (press, release), (release, n), (0, 0), False)
    min_rest = max(2, samples_for(MIN_REST_S, rate_hz))
    rest_use = samples_for(REST_USE_S, rate_hz)

    search_begin = press - min(press, samples_for(SEARCH_BEFORE_S, rate_hz))
    search_end = min(n, release + samples_for(SEARCH_AFTER_S, rate_hz))
    search_begin = max(search_begin, min(min_rest, press))
    search_end = min(search_end, n - min(min_rest, n - release))

    ref_before = (search_begin - min(search_begin, rest_use), search_begin)
    ref_after = (search_end, min(n, search_end + rest_use))
    size_before = ref_before[1] - ref_before[0]
    size_after = max(0, ref_after[1] - ref_after[0])
    if size_before < min_rest and size_after < min_rest:
        return fallback
    use_before = ref_before if size_before >= min_rest else ref_after
    use_after = ref_after if size_after >= min_rest else ref_before
    before = f[use_before[0]:use_before[1]].mean(axis=0)
    after = f[use_after[0]:use_after[1]].mean(axis=0)

    # Departure from a gravity vector moving linearly from `before` to `after` across
    # the search range, as a centred moving average of half-width h.
    k = np.arange(n, dtype=np.float64)
    if search_end > search_begin:
        u = np.clip((k - search_begin) / (search_end - search_begin), 0.0, 1.0)
    else:
        u = (k >= search_end).astype(np.float64)
    d = f - (before + u[:, None] * (after - before))
    h = samples_for(SMOOTHING_S / 2.0, rate_hz)
    c = np.zeros((n + 1, 3))
    np.cumsum(d, axis=0, out=c[1:])
    lo = np.maximum(np.arange(n) - h, 0)
    hi = np.minimum(np.arange(n) + h + 1, n)
    departure = np.linalg.norm((c[hi] - c[lo]) / (hi - lo)[:, None], axis=1)

    values = np.concatenate((departure[use_before[0]:use_before[1]], departure[use_after[0]:use_after[1]]))
    noise = float(np.partition(values, len(values) // 2)[len(values) // 2])   # nth_element's median
    threshold = max(THRESHOLD_SIGMA * noise, MIN_THRESHOLD_G)

    above = np.flatnonzero(departure[search_begin:search_end] > threshold)
    if len(above) == 0:
        return fallback
    first = search_begin + int(above[0])
    last = search_begin + int(above[-1])
    low = EDGE_FRACTION * threshold
    quiet_before = np.flatnonzero(departure[search_begin:first] <= low)
    first = search_begin + int(quiet_before[-1]) + 1 if len(quiet_before) else search_begin
    quiet_after = np.flatnonzero(departure[last + 1:search_end] <= low)
    last = last + int(quiet_after[0]) if len(quiet_after) else max(last, search_end - 1)

    pad = samples_for(PADDING_S, rate_hz)
    t1 = first - min(first, pad)
    t2 = min(n, last + 1 + pad)
    return ((t1 - min(t1, rest_use), t1), (t1, t2), (t2, min(n, t2 + rest_use)), (last + 1, t2), True)


def index_of(*ranges):
    return np.concatenate([np.arange(b, e) for b, e in ranges])


def trapezoid(x, dt):
    """y_k = y_{k−1} + T/2·(x_k + x_{k−1}) from rest (x_{−1} = y_{−1} = 0)."""
    return dt * np.cumsum(x, axis=0) - 0.5 * dt * x


def rest_noise_axis(a):
    if len(a) < 2:
        return 0.0
    return math.sqrt(float(((a - a.mean(axis=0)) ** 2).sum()) / (3.0 * (len(a) - 1)))


def max_deviation(a):
    if len(a) == 0:
        return 0.0
    return float(np.linalg.norm(a - a.mean(axis=0), axis=1).max())


def gravity_in_body(roll, pitch):
    return np.array([-math.sin(pitch), math.sin(roll) * math.cos(pitch), math.cos(roll) * math.cos(pitch)])


def estimate_stroke(index, t, body, taps, window, rate_hz, range_g):
    start, press_abs, release_abs, end, end_of_data = window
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

    f = fir_zero_delay(bw, taps)
    rest_before, motion, rest_after, still_tail, refined = refine_motion_bounds(f, press, release, rate_hz)
    if not refined:
        warnings.append("refinement-failed")
    m = motion[1] - motion[0]
    if m < 2:
        warnings.append("short-rest-window")
        return result

    # The gravity trend: a least-squares line through both rests (gravity_trend.cpp).
    rest = index_of(rest_before, rest_after)
    if len(rest):
        t_ref = tw[rest].mean()
        at_ref = f[rest].mean(axis=0)
        dtr = tw[rest] - t_ref
        stt = float(dtr @ dtr)
        slope = dtr @ (f[rest] - at_ref) / stt if stt > 1e-6 else np.zeros(3)
    else:
        t_ref, at_ref, slope = 0.0, np.array([0.0, 0.0, 1.0]), np.zeros(3)
    gravity = at_ref + (tw - t_ref)[:, None] * slope
    roll = np.arctan2(gravity[:, 1], gravity[:, 2])
    pitch = np.arctan2(-gravity[:, 0], np.hypot(gravity[:, 1], gravity[:, 2]))
    # a_n = C_b^n(φ, θ, 0)·(f − g_trend), seed eq. 2.18 with yaw 0.
    sr, cr, sp, cp = np.sin(roll), np.cos(roll), np.sin(pitch), np.cos(pitch)
    x = f - gravity
    nav = g * np.stack((cp * x[:, 0] + sr * sp * x[:, 1] + cr * sp * x[:, 2],
                        cr * x[:, 1] - sr * x[:, 2],
                        -sp * x[:, 0] + sr * cp * x[:, 1] + cr * cp * x[:, 2]), axis=1)
    roll_start, pitch_start = float(roll[motion[0]]), float(pitch[motion[0]])
    roll_end, pitch_end = float(roll[motion[1] - 1]), float(pitch[motion[1] - 1])
    tilt_change = math.acos(min(1.0, max(-1.0, float(gravity_in_body(roll_start, pitch_start)
                                                     @ gravity_in_body(roll_end, pitch_end)))))

    # seed eq. 5.36: k_a·τ + b_a fitted to a_n over both rests, then eq. 3.19's constant.
    compensated = nav[motion[0]:motion[1]].copy()
    tau_motion = np.arange(m, dtype=np.float64) * dt
    if len(rest) >= ZVC_MIN_REST_SAMPLES and rest_before[1] > rest_before[0] and rest_after[1] > rest_after[0]:
        design = np.stack((np.ones(len(rest)), (rest - motion[0]) * dt), axis=1)
        coeffs = np.linalg.solve(design.T @ design, design.T @ nav[rest])
        compensated -= coeffs[0] + tau_motion[:, None] * coeffs[1]
    velocity = trapezoid(compensated, dt)
    compensated -= (velocity[-1] - velocity[0]) / ((m - 1) * dt)
    velocity = trapezoid(compensated, dt)
    position = trapezoid(velocity, dt)

    displacement = position[-1]
    distance_m = float(np.linalg.norm(displacement))
    path_length_m = float(np.linalg.norm(np.diff(position, axis=0), axis=1).sum())
    peak_accel = float(np.linalg.norm(compensated, axis=1).max())
    start_s, end_s = float(tw[motion[0]]), float(tw[motion[1] - 1])
    button_start_s = float(tw[min(press, n - 1)])
    button_end_s = float(tw[min(max(release, 1), n) - 1])

    # Warnings (stroke_estimator.cpp, same order).
    size_before = rest_before[1] - rest_before[0]
    size_after = max(0, rest_after[1] - rest_after[0])
    min_rest = MIN_REST_S * rate_hz
    if size_before < min_rest or size_after < min_rest:
        warnings.append("short-rest-window")
    if (max_deviation(f[rest_before[0]:rest_before[1]]) > MOVED_DURING_REST_G
            or max_deviation(f[rest_after[0]:rest_after[1]]) > MOVED_DURING_REST_G):
        warnings.append("moved-during-rest")
    if (np.abs(bw[motion[0]:motion[1]]) >= range_g - 1.0 / COUNTS_PER_G).any():
        warnings.append("saturation")
    steps = np.diff(tw)
    if (steps > 1.5 * dt).any():
        warnings.append("dropped-samples")
    if math.degrees(tilt_change) > LARGE_TILT_CHANGE_DEG:
        warnings.append("large-tilt-change")
    if end_of_data and size_after < min_rest:
        warnings.append("truncated-by-end-of-data")

    # Uncertainty (error_model.cpp, seed ch. 5).
    motion_only_end = still_tail[0] if still_tail[1] > still_tail[0] else motion[1]
    t_motion = max((motion_only_end - motion[0] - 1.0) / rate_hz, dt)
    t_int = max((m - 1.0) / rate_hz, 0.0)
    noise_axis = g * max(rest_noise_axis(bw[rest_before[0]:rest_before[1]]),
                         rest_noise_axis(bw[rest_after[0]:rest_after[1]]))
    rest_samples = min(size_before, size_after)
    noise_cm = 100.0 * noise_axis * math.sqrt(dt * t_int ** 3 / 12.0)
    tilt_cm = 100.0 * g * math.sin(0.25 * tilt_change) * t_int ** 2 / 8.0
    rest_mean_sigma = noise_axis / math.sqrt(rest_samples / 2.0) if rest_samples > 0 else noise_axis
    bias_cm = 100.0 * rest_mean_sigma * t_int ** 2 / 6.0
    ratio = SEGMENTATION_SIGMA_S / t_motion
    segmentation_cm = 100.0 * math.sqrt(2.0) * 15.0 * distance_m * ratio * ratio
    resolution_ms2 = g / COUNTS_PER_G
    resolution_cm = 0.0
    if peak_accel < VISIBLE_PEAK_COUNTS * resolution_ms2:
        tt = max(t_motion, button_end_s - button_start_s)
        resolution_cm = 100.0 * resolution_ms2 * tt * tt / (10.0 / math.sqrt(3.0))
        warnings.append("below-resolution")
    uncertainty_cm = math.sqrt(noise_cm ** 2 + tilt_cm ** 2 + bias_cm ** 2 + segmentation_cm ** 2
                               + resolution_cm ** 2)

    result.update({
        "start_s": start_s, "end_s": end_s, "duration_s": end_s - start_s,
        "distance_cm": distance_m * 100.0, "displacement_cm": (displacement * 100.0).tolist(),
        "path_length_cm": path_length_m * 100.0, "uncertainty_cm": uncertainty_cm,
        "tilt_change_deg": math.degrees(tilt_change),
        "button_start_s": button_start_s, "button_end_s": button_end_s, "peak_accel_ms2": peak_accel,
        "roll_start_deg": math.degrees(roll_start), "pitch_start_deg": math.degrees(pitch_start),
        "roll_end_deg": math.degrees(roll_end), "pitch_end_deg": math.degrees(pitch_end),
    })
    return result


def process(session, calibration):
    t, raw, button, rate_hz, range_g = read_session(session)
    body = calibrate(raw, calibration)
    taps = fir_design(FIR_ORDER, FIR_CUTOFF_HZ, rate_hz)
    windows = stroke_windows(button, len(t), rate_hz)
    strokes = [estimate_stroke(i, t, body, taps, w, rate_hz, range_g) for i, w in enumerate(windows)]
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
