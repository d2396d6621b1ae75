#!/usr/bin/python3
"""Scores accelnav-cli on a set written by simulate_sets.py.

    score.py DIR [--cli PATH] [--preset improved|thesis] [--cal six|full]
             [--per-stroke] [--json] [--workers 2] [--extra-args ARG ...]

Runs `accelnav-cli process SESSION --calibration CAL --json [--preset P] [extra args]` on
every session_XXX.csv of DIR, matches the estimated strokes to truth_XXX.json by time
overlap and prints the set's figures (errors are distance_cm − true length, in cm).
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

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.abspath(os.path.join(HERE, "..", "..", ".."))
DEFAULT_CLIS = [os.path.join(REPO, "build", "ci", "app", "accelnav-cli"),
                os.path.join(REPO, "build", "release", "app", "accelnav-cli"),
                os.path.join(REPO, "build", "dev", "app", "accelnav-cli")]


def run_one(job):
    cli, session, cal, preset, extra = job
    cmd = [cli, "process", session, "--calibration", cal, "--json"]
    if preset:
        cmd += ["--preset", preset]
    cmd += extra
    try:
        done = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    except (OSError, subprocess.TimeoutExpired) as problem:
        return session, None, str(problem)
    if done.returncode != 0:
        return session, None, "exit %d: %s" % (done.returncode, done.stderr.strip()[:500])
    try:
        return session, json.loads(done.stdout), done.stderr.strip()
    except ValueError as problem:
        return session, None, "unreadable JSON: %s" % problem


def overlap(a0, a1, b0, b1):
    return max(0.0, min(a1, b1) - max(a0, b0))


def match(truth_strokes, est_strokes):
    """One-to-one, greedy by the largest time overlap of [motion start, end] and [start_s, end_s]."""
    pairs = []
    for i, t in enumerate(truth_strokes):
        for j, e in enumerate(est_strokes):
            o = overlap(t["motion_start_s"], t["motion_end_s"], e["start_s"], e["end_s"])
            if o > 0:
                pairs.append((o, i, j))
    pairs.sort(reverse=True)
    used_t, used_e, out = set(), set(), {}
    for o, i, j in pairs:
        if i in used_t or j in used_e:
            continue
        used_t.add(i)
        used_e.add(j)
        out[i] = j
    return out, len(est_strokes) - len(used_e)


def rms(values):
    return math.sqrt(sum(v * v for v in values) / len(values)) if values else float("nan")


def summarise(rows, missed, spurious, failed):
    errors = [r["error_cm"] for r in rows]
    short = [r for r in rows if r["true_duration_s"] <= 1.0]
    short_err = [r["error_cm"] for r in short]
    abs_err = [abs(e) for e in errors]
    with_u = [r for r in rows if r["uncertainty_cm"] is not None and r["uncertainty_cm"] > 0]
    return {
        "n": len(rows),
        "n_le_1s": len(short),
        "missed": missed,
        "spurious": spurious,
        "failed_sessions": failed,
        "rms_cm_le_1s": rms(short_err),
        "rms_cm_all": rms(errors),
        "mean_error_cm": statistics.fmean(errors) if errors else float("nan"),
        "median_abs_cm": statistics.median(abs_err) if abs_err else float("nan"),
        "max_abs_cm_le_1s": max((abs(e) for e in short_err), default=float("nan")),
        "max_abs_cm_all": max(abs_err, default=float("nan")),
        "over_1cm": sum(1 for e in abs_err if e > 1.0),
        "coverage_1sigma": (sum(1 for r in with_u if abs(r["error_cm"]) <= r["uncertainty_cm"]) / len(with_u)
                            if with_u else float("nan")),
        "coverage_2sigma": (sum(1 for r in with_u if abs(r["error_cm"]) <= 2 * r["uncertainty_cm"]) / len(with_u)
                            if with_u else float("nan")),
        "mean_uncertainty_cm": statistics.fmean(r["uncertainty_cm"] for r in with_u) if with_u else float("nan"),
        "mean_distance_cm": statistics.fmean(r["distance_cm"] for r in rows) if rows else float("nan"),
        "mean_true_length_cm": statistics.fmean(r["true_length_cm"] for r in rows) if rows else float("nan"),
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dir")
    ap.add_argument("--cli", help="accelnav-cli to run (default: the repository's build/ci, release or dev)")
    ap.add_argument("--preset", help="passed as --preset (default: the CLI's default)")
    ap.add_argument("--cal", choices=["six", "full"], help="calibration file (default: the set's own default)")
    ap.add_argument("--per-stroke", action="store_true", help="print every stroke's truth and estimate")
    ap.add_argument("--json", action="store_true", help="print the summary as JSON")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--extra-args", nargs=argparse.REMAINDER, default=[],
                    help="everything after this is passed to accelnav-cli process")
    args = ap.parse_args()

    cli = args.cli or next((c for c in DEFAULT_CLIS if os.access(c, os.X_OK)), None)
    if not cli or not os.access(cli, os.X_OK):
        sys.exit("score.py: no accelnav-cli found (give --cli PATH)")
    meta = {}
    if os.path.exists(os.path.join(args.dir, "set.json")):
        with open(os.path.join(args.dir, "set.json"), encoding="utf-8") as f:
            meta = json.load(f)
    cal_name = args.cal or meta.get("default_cal", "six")
    cal = os.path.join(args.dir, "cal_%s.json" % cal_name)
    sessions = sorted(glob.glob(os.path.join(args.dir, "session_*.csv")))
    if not sessions:
        sys.exit("score.py: no session_*.csv in %s" % args.dir)

    jobs = [(cli, s, cal, args.preset, args.extra_args) for s in sessions]
    with multiprocessing.Pool(max(1, args.workers)) as pool:
        results = pool.map(run_one, jobs)

    rows, missed, spurious, failed = [], 0, 0, []
    for session, result, message in results:
        tag = os.path.basename(session)[len("session_"):-len(".csv")]
        with open(os.path.join(args.dir, "truth_%s.json" % tag), encoding="utf-8") as f:
            truth = json.load(f)
        if result is None:
            failed.append("%s: %s" % (os.path.basename(session), message))
            missed += len(truth["strokes"])
            continue
        est = result.get("strokes", [])
        pairs, extra = match(truth["strokes"], est)
        spurious += extra
        for i, t in enumerate(truth["strokes"]):
            if i not in pairs:
                missed += 1
                if args.per_stroke:
                    print("%s#%d  true %.3f cm  MISSED" % (tag, i, t["length_cm"]))
                continue
            e = est[pairs[i]]
            u = e.get("uncertainty_cm")
            row = {
                "session": tag, "stroke": i,
                "true_length_cm": t["length_cm"], "true_duration_s": t["motion_end_s"] - t["motion_start_s"],
                "distance_cm": e["distance_cm"], "uncertainty_cm": u,
                "error_cm": e["distance_cm"] - t["length_cm"],
                "true_tilt_change_deg": t.get("tilt_change_deg"),
                "est_tilt_change_deg": e.get("tilt_change_deg"),
                "start_error_s": e["start_s"] - t["motion_start_s"], "end_error_s": e["end_s"] - t["motion_end_s"],
                "warnings": e.get("warnings", []),
            }
            rows.append(row)

    summary = summarise(rows, missed, spurious, len(failed))
    summary.update({"set": meta.get("set", os.path.basename(os.path.normpath(args.dir))),
                    "preset": args.preset or "(default)", "calibration": cal_name,
                    "extra_args": args.extra_args})

    if args.per_stroke:
        print("%-8s %8s %7s %8s %7s %8s %7s %7s %7s %s" % ("stroke", "true cm", "dur s", "est cm", "u cm",
                                                      "err cm", "tilt°", "dt0 s", "dt1 s", "warnings"))
        for r in rows:
            print("%-8s %8.3f %7.3f %8.3f %7s %+8.3f %7.2f %+7.3f %+7.3f %s" % (
                "%s#%d" % (r["session"], r["stroke"]), r["true_length_cm"], r["true_duration_s"],
                r["distance_cm"], "%.3f" % r["uncertainty_cm"] if r["uncertainty_cm"] is not None else "-",
                r["error_cm"], r["true_tilt_change_deg"] or 0.0, r["start_error_s"], r["end_error_s"],
                ",".join(r["warnings"])))
    for line in failed:
        print("failed:", line, file=sys.stderr)
    if args.json:
        print(json.dumps(summary, indent=1))
        return 0
    s = summary
    print("set %s, preset %s, calibration %s%s" % (s["set"], s["preset"], s["calibration"],
                                                  (", extra " + " ".join(s["extra_args"])) if s["extra_args"] else ""))
    print("  n %d (≤1 s: %d), missed %d, spurious %d, failed sessions %d" % (
        s["n"], s["n_le_1s"], s["missed"], s["spurious"], s["failed_sessions"]))
    print("  RMS ≤1 s %.3f cm (all %.3f), mean error %+.3f, median |err| %.3f, max |err| ≤1 s %.3f (all %.3f)" % (
        s["rms_cm_le_1s"], s["rms_cm_all"], s["mean_error_cm"], s["median_abs_cm"], s["max_abs_cm_le_1s"],
        s["max_abs_cm_all"]))
    print("  |err| > 1 cm: %d; coverage ≤1σ %.0f %%, ≤2σ %.0f %% (mean σ %.3f cm); mean distance %.3f cm (true %.3f)" % (
        s["over_1cm"], 100 * s["coverage_1sigma"], 100 * s["coverage_2sigma"], s["mean_uncertainty_cm"],
        s["mean_distance_cm"], s["mean_true_length_cm"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
