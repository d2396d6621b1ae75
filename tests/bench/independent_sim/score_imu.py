#!/usr/bin/python3
"""Scores accelnav-cli on a 6-axis set written by simulate_imu_sets.py.

    score_imu.py DIR [--cli PATH] [--workers 2] [--per-stroke] [--json] [--extra-args ARG ...]

For every DIR/session_XXX/ (each its own simulated device) it runs

    accelnav-cli calibrate calibration_session.csv --model full -o cal.json
    accelnav-cli pivot pivot_session.csv --calibration cal.json -o cal_tip.json
    accelnav-cli pivot pivot_one_axis.csv --calibration cal.json -o one_axis_tip.json  (must be refused)
    accelnav-cli process session.csv --calibration cal_tip.json --json                  (default preset)
    accelnav-cli process session.csv --calibration cal_tip.json --json --preset improved
                                                       (+ --segmentation auto without a button)

writing the calibrations into the session's directory, matches the estimated strokes with
truth.json by time overlap and prints the set's figures beside the issue's acceptance. A
command or a result field that this CLI does not have yet is reported as "not available".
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
DEFAULT_CLI = os.path.join(REPO, "build", "ci", "app", "accelnav-cli")
NA = "not available"

# acceptance of the held-out check (issue: a pointer with a gyroscope)
ACCEPT = dict(length_rms_cm=0.12, worst_cm=0.5, closure_median_cm=0.5, coverage=(0.55, 0.85),
              closure_ratio=3.0, pivot_mm=2.0)


def call(cmd):
    try:
        done = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    except (OSError, subprocess.TimeoutExpired) as problem:
        return -1, "", str(problem)
    return done.returncode, done.stdout, done.stderr.strip()


def unknown_command(rc, err):
    return rc != 0 and "unknown command" in err


def first_line(text):
    return text.splitlines()[0][:300] if text else ""


def process(cli, session, cal, preset, extra):
    cmd = [cli, "process", session, "--json"]
    if cal:
        cmd += ["--calibration", cal]
    if preset:
        cmd += ["--preset", preset]
    cmd += extra
    rc, out, err = call(cmd)
    if rc != 0:
        return {"error": "exit %d: %s" % (rc, first_line(err))}
    try:
        return {"doc": json.loads(out), "stderr": err}
    except ValueError as problem:
        return {"error": "unreadable JSON: %s" % problem}


def run_session(job):
    """All CLI steps of one session directory; returns what each step gave."""
    cli, sdir, has_button, extra = job
    rec = {"dir": sdir}
    cal = os.path.join(sdir, "cal.json")
    tip = os.path.join(sdir, "cal_tip.json")
    one = os.path.join(sdir, "one_axis_tip.json")
    for stale in (cal, tip, one):
        if os.path.exists(stale):
            os.remove(stale)
    rc, _, err = call([cli, "calibrate", os.path.join(sdir, "calibration_session.csv"), "--model", "full", "-o", cal])
    rec["calibrate"] = "ok" if rc == 0 and os.path.exists(cal) else "refused: exit %d: %s" % (rc, first_line(err))
    with_cal = ["--calibration", cal] if rec["calibrate"] == "ok" else []

    rc, _, err = call([cli, "pivot", os.path.join(sdir, "pivot_session.csv")] + with_cal + ["-o", tip])
    if unknown_command(rc, err):
        rec["pivot"] = NA
    elif rc == 0 and os.path.exists(tip):
        rec["pivot"] = "ok"
        with open(tip, encoding="utf-8") as f:
            doc = json.load(f)
        rec["tip_offset_cm"] = doc.get("tip_offset_cm")
        rec["pivot_residual_mm"] = doc.get("pivot_residual_mm")
    else:
        rec["pivot"] = "failed: exit %d: %s" % (rc, first_line(err))
    if rec["pivot"] != NA:
        rc, _, err = call([cli, "pivot", os.path.join(sdir, "pivot_one_axis.csv")] + with_cal + ["-o", one])
        rec["one_axis_refused"] = rc != 0 and not os.path.exists(one)
        rec["one_axis_message"] = first_line(err)

    use = tip if rec["pivot"] == "ok" else (cal if with_cal else None)
    rec["process_calibration"] = os.path.basename(use) if use else None
    session = os.path.join(sdir, "session.csv")
    rec["default"] = process(cli, session, use, None, extra)
    # without a button the accelerometer-only presets find strokes only with --segmentation auto
    rec["improved"] = process(cli, session, use, "improved",
                              (["--segmentation", "auto"] if not has_button else []) + extra)
    return rec


def overlap(a0, a1, b0, b1):
    return max(0.0, min(a1, b1) - max(a0, b0))


def match(truth_strokes, est_strokes):
    """One-to-one, greedy by the largest overlap of the true motion and [start_s, end_s]."""
    pairs = sorted(((overlap(t["motion_start_s"], t["motion_end_s"], e["start_s"], e["end_s"]), i, j)
                    for i, t in enumerate(truth_strokes) for j, e in enumerate(est_strokes)), reverse=True)
    used_t, used_e, out = set(), set(), {}
    for o, i, j in pairs:
        if o <= 0 or i in used_t or j in used_e:
            continue
        used_t.add(i)
        used_e.add(j)
        out[i] = j
    return out, len(est_strokes) - len(used_e)


def wrap_deg(x):
    return math.remainder(x, 360.0)


def quat_angle_deg(a, b):
    dot = abs(sum(x * y for x, y in zip(a, b))) / math.sqrt(sum(x * x for x in a) * sum(y * y for y in b))
    return 2.0 * math.degrees(math.acos(min(1.0, dot)))


def score_run(truth, run):
    """Rows per matched stroke and the session's closure for one process run."""
    out = {"rows": [], "missed": 0, "spurious": 0, "closure_cm": None, "failed": None, "preset": None}
    if "error" in run:
        out["failed"] = run["error"]
        out["missed"] = len(truth["strokes"])
        return out
    doc = run["doc"]
    out["preset"] = doc.get("preset")
    est = doc.get("strokes", [])
    pairs, out["spurious"] = match(truth["strokes"], est)
    for i, t in enumerate(truth["strokes"]):
        if i not in pairs:
            out["missed"] += 1
            continue
        e = est[pairs[i]]
        row = {"stroke": i, "true_cm": t["length_cm"], "est_cm": e["distance_cm"],
               "err_cm": e["distance_cm"] - t["length_cm"], "u_cm": e.get("uncertainty_cm"),
               "pos_err_cm": None, "pos_u_cm": e.get("position_uncertainty_cm"),
               "heading_err_deg": None, "orientation_err_deg": None, "warnings": e.get("warnings", [])}
        if e.get("position_cm") is not None:
            row["pos_err_cm"] = [p - q for p, q in zip(e["position_cm"], t["end_position_cm"])]
        if e.get("heading_deg") is not None:
            row["heading_err_deg"] = wrap_deg(e["heading_deg"] - t["heading_end_deg"])
        if e.get("orientation_end") is not None:
            row["orientation_err_deg"] = quat_angle_deg(e["orientation_end"], t["orientation_end"])
        out["rows"].append(row)
    if est and est[-1].get("position_cm") is not None:
        out["closure_cm"] = math.sqrt(sum(x * x for x in est[-1]["position_cm"]))
    return out


def rms(values):
    return math.sqrt(sum(v * v for v in values) / len(values)) if values else None


def share(flags):
    return sum(1 for f in flags if f) / len(flags) if flags else None


def summarise(scored):
    rows = [r for s in scored for r in s["rows"]]
    errs = [r["err_cm"] for r in rows]
    with_u = [r for r in rows if r["u_cm"] is not None]
    pos = [r for r in rows if r["pos_err_cm"] is not None]
    pos_axes = [abs(e) <= u for r in pos if r["pos_u_cm"] is not None for e, u in zip(r["pos_err_cm"], r["pos_u_cm"])]
    heads = [r["heading_err_deg"] for r in rows if r["heading_err_deg"] is not None]
    orients = [r["orientation_err_deg"] for r in rows if r["orientation_err_deg"] is not None]
    closures = [s["closure_cm"] for s in scored if s["closure_cm"] is not None]
    presets = sorted({s["preset"] for s in scored if s["preset"]})
    return {
        "preset": ",".join(presets) if presets else None,
        "failed_sessions": sum(1 for s in scored if s["failed"]),
        "failures": [s["failed"] for s in scored if s["failed"]],
        "n": len(rows),
        "missed": sum(s["missed"] for s in scored),
        "spurious": sum(s["spurious"] for s in scored),
        "length_rms_cm": rms(errs),
        "length_max_abs_cm": max((abs(e) for e in errs), default=None),
        "over_0_5cm": sum(1 for e in errs if abs(e) > 0.5) if errs else None,
        "mean_error_cm": statistics.fmean(errs) if errs else None,
        "length_coverage_1sigma": share([abs(r["err_cm"]) <= r["u_cm"] for r in with_u]),
        "mean_uncertainty_cm": statistics.fmean(r["u_cm"] for r in with_u) if with_u else None,
        "position_rms_cm": rms([math.sqrt(sum(x * x for x in r["pos_err_cm"])) for r in pos]),
        "position_coverage_1sigma": share(pos_axes),
        "closure_median_cm": statistics.median(closures) if closures else None,
        "closure_max_cm": max(closures) if closures else None,
        "heading_rms_deg": rms(heads),
        "orientation_rms_deg": rms(orients),
    }


def fmt(value, spec="%.3f", pct=False):
    if value is None:
        return NA
    return ("%.0f %%" % (100 * value)) if pct else (spec % value)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dir", help="a set directory written by simulate_imu_sets.py")
    ap.add_argument("--cli", default=DEFAULT_CLI, help="accelnav-cli to run (default build/ci/app/accelnav-cli)")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--per-stroke", action="store_true", help="one line per stroke and preset")
    ap.add_argument("--json", action="store_true", help="print the summary as JSON")
    ap.add_argument("--extra-args", nargs=argparse.REMAINDER, default=[],
                    help="everything after this is passed to both accelnav-cli process runs")
    args = ap.parse_args()

    if not os.access(args.cli, os.X_OK):
        sys.exit("score_imu.py: %s is not an executable accelnav-cli (give --cli PATH)" % args.cli)
    sdirs = sorted(d for d in glob.glob(os.path.join(args.dir, "session_*")) if os.path.exists(os.path.join(d, "truth.json")))
    if not sdirs:
        sys.exit("score_imu.py: no session_*/truth.json in %s" % args.dir)
    truths = []
    for d in sdirs:
        with open(os.path.join(d, "truth.json"), encoding="utf-8") as f:
            truths.append(json.load(f))
    with multiprocessing.Pool(max(1, args.workers)) as pool:
        recs = pool.map(run_session, [(args.cli, d, t.get("has_button", True), args.extra_args)
                                      for d, t in zip(sdirs, truths)])
    scored = {k: [score_run(t, r[k]) for t, r in zip(truths, recs)] for k in ("default", "improved")}
    summary = {k: summarise(v) for k, v in scored.items()}
    default_preset = summary["default"]["preset"]
    imu_available = default_preset == "imu"

    # calibration and pivot
    cal_ok = sum(1 for r in recs if r["calibrate"] == "ok")
    pivot_states = [r["pivot"] for r in recs]
    tip_err = []
    residuals = []
    for t, r in zip(truths, recs):
        if r["pivot"] == "ok" and r.get("tip_offset_cm") is not None:
            tip_err.append(10.0 * math.sqrt(sum((a - b) ** 2 for a, b in zip(r["tip_offset_cm"], t["device"]["tip_offset_cm"]))))
        if r.get("pivot_residual_mm") is not None:
            residuals.append(r["pivot_residual_mm"])
    pivot = {
        "available": all(p != NA for p in pivot_states),
        "ok": sum(1 for p in pivot_states if p == "ok"),
        "failures": [p for p in pivot_states if p not in ("ok", NA)],
        "tip_error_median_mm": statistics.median(tip_err) if tip_err else None,
        "tip_error_max_mm": max(tip_err) if tip_err else None,
        "residual_median_mm": statistics.median(residuals) if residuals else None,
        "one_axis_refused": sum(1 for r in recs if r.get("one_axis_refused")),
        "one_axis_tried": sum(1 for r in recs if "one_axis_refused" in r),
    }
    imu = summary["default"] if imu_available else None
    ratio = None
    if imu and imu["closure_median_cm"] and summary["improved"]["closure_median_cm"] is not None:
        ratio = summary["improved"]["closure_median_cm"] / imu["closure_median_cm"]

    def check(value, good):
        return NA if value is None else ("pass" if good(value) else "FAIL")

    lo, hi = ACCEPT["coverage"]
    acceptance = {
        "length_rms_le_0.12cm": check(imu and imu["length_rms_cm"], lambda v: v <= ACCEPT["length_rms_cm"]),
        "no_stroke_over_0.5cm": check(imu and imu["length_max_abs_cm"], lambda v: v <= ACCEPT["worst_cm"]),
        "median_closure_le_0.5cm": check(imu and imu["closure_median_cm"], lambda v: v <= ACCEPT["closure_median_cm"]),
        "length_coverage_55_85": check(imu and imu["length_coverage_1sigma"], lambda v: lo <= v <= hi),
        "position_coverage_55_85": check(imu and imu["position_coverage_1sigma"], lambda v: lo <= v <= hi),
        "improved_closure_3x_worse": check(ratio, lambda v: v >= ACCEPT["closure_ratio"]),
        "pivot_tip_within_2mm": check(pivot["tip_error_max_mm"], lambda v: v <= ACCEPT["pivot_mm"]),
        "one_axis_pivot_refused": check(pivot["one_axis_tried"] or None,
                                        lambda v: pivot["one_axis_refused"] == pivot["one_axis_tried"]),
    }
    meta = {}
    if os.path.exists(os.path.join(args.dir, "set.json")):
        with open(os.path.join(args.dir, "set.json"), encoding="utf-8") as f:
            meta = json.load(f)
    result = {"set": meta.get("set", os.path.basename(os.path.normpath(args.dir))), "cli": args.cli,
              "sessions": len(sdirs), "strokes": sum(len(t["strokes"]) for t in truths),
              "calibrations_accepted": cal_ok, "calibration_refusals": [r["calibrate"] for r in recs if r["calibrate"] != "ok"],
              "default_preset": default_preset, "imu_available": imu_available,
              "imu": imu, "improved": summary["improved"], "closure_ratio_improved_over_imu": ratio,
              "pivot": pivot, "acceptance": acceptance}

    if args.per_stroke:
        print("%-12s %-9s %7s %7s %7s %7s %22s %8s %8s %s" % ("stroke", "preset", "true cm", "est cm", "err cm", "u cm",
                                                               "position err cm", "head°", "orient°", "warnings"))
        for kind in ("default", "improved"):
            for d, s in zip(sdirs, scored[kind]):
                for r in s["rows"]:
                    pe = r["pos_err_cm"]
                    print("%-12s %-9s %7.3f %7.3f %+7.3f %7s %22s %8s %8s %s" % (
                        "%s#%d" % (os.path.basename(d)[len("session_"):], r["stroke"]), s["preset"] or kind,
                        r["true_cm"], r["est_cm"], r["err_cm"], fmt(r["u_cm"]),
                        "[%+.2f %+.2f %+.2f]" % tuple(pe) if pe else "-",
                        fmt(r["heading_err_deg"], "%+.2f") if r["heading_err_deg"] is not None else "-",
                        fmt(r["orientation_err_deg"], "%.2f") if r["orientation_err_deg"] is not None else "-",
                        ",".join(r["warnings"])))
    if args.json:
        print(json.dumps(result, indent=1))
        return 0

    print("set %s: %d sessions (devices), %d strokes; %s" % (result["set"], result["sessions"], result["strokes"], args.cli))
    print("calibrate --model full: %d accepted, %d refused" % (cal_ok, len(sdirs) - cal_ok))
    for why in result["calibration_refusals"][:3]:
        print("  " + why)
    if not pivot["available"]:
        print("pivot: %s (the CLI has no 'pivot' command); process uses cal.json, without a tip offset" % NA)
    else:
        print("pivot: %d of %d fitted; tip offset error median %s mm, max %s mm; residual median %s mm; "
              "one-axis recording refused %d of %d" % (
                  pivot["ok"], len(sdirs), fmt(pivot["tip_error_median_mm"], "%.2f"), fmt(pivot["tip_error_max_mm"], "%.2f"),
                  fmt(pivot["residual_median_mm"], "%.2f"), pivot["one_axis_refused"], pivot["one_axis_tried"]))
        for why in pivot["failures"][:3]:
            print("  " + why)
    if not imu_available:
        print("imu: %s (the CLI's default preset on these sessions is %s)" % (NA, default_preset or "unknown"))
    rows = [
        ("strokes matched / missed / spurious", lambda s: "%d / %d / %d" % (s["n"], s["missed"], s["spurious"])),
        ("failed sessions", lambda s: "%d" % s["failed_sessions"]),
        ("per-stroke length RMS (cm)", lambda s: fmt(s["length_rms_cm"])),
        ("max |length error| (cm)", lambda s: fmt(s["length_max_abs_cm"])),
        ("strokes off by > 0.5 cm", lambda s: fmt(s["over_0_5cm"], "%d")),
        ("mean length error (cm)", lambda s: fmt(s["mean_error_cm"], "%+.3f")),
        ("length 1σ coverage", lambda s: fmt(s["length_coverage_1sigma"], pct=True)),
        ("mean length σ (cm)", lambda s: fmt(s["mean_uncertainty_cm"])),
        ("chained position RMS, 3D (cm)", lambda s: fmt(s["position_rms_cm"])),
        ("position 1σ coverage (per axis)", lambda s: fmt(s["position_coverage_1sigma"], pct=True)),
        ("median polygon closure (cm)", lambda s: fmt(s["closure_median_cm"])),
        ("max polygon closure (cm)", lambda s: fmt(s["closure_max_cm"])),
        ("heading RMS error (deg)", lambda s: fmt(s["heading_rms_deg"], "%.2f")),
        ("end orientation RMS error (deg)", lambda s: fmt(s["orientation_rms_deg"], "%.2f")),
    ]
    print("%-38s %-18s %-18s" % ("", "imu (default)", "improved"))
    for name, get in rows:
        print("%-38s %-18s %-18s" % (name, get(imu) if imu else NA, get(summary["improved"])))
    print("%-38s %s" % ("closure ratio improved / imu", fmt(ratio, "%.1f")))
    for kind in ("default", "improved"):
        for why in summary[kind]["failures"][:3]:
            print("failed (%s): %s" % (kind, why))
    print("acceptance: " + ", ".join("%s %s" % (k, v) for k, v in acceptance.items()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
