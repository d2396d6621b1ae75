#!/usr/bin/env python3
"""Draws preset imu's paths of x-io's two foot-mounted walks (data/xio-gait) as an SVG.

    plot_walks.py [--cli build/ci/app/accelnav-cli] [-o resources/screenshots/xio_walks.svg]

For each walk it runs `accelnav-cli process WALK --json --trajectory`, places every stride's
smoothed path at its chained start (position_cm − displacement_cm) and draws the top view
(x–y) and the height against time, with the start, the end and the end's distance from the
start. Python 3 standard library only.
"""
import argparse
import json
import math
import pathlib
import subprocess
import sys

WALKS = ("short_walk", "long_walk")
PANEL_W, PANEL_H, MARGIN = 420, 300, 46


def walk_path(cli, csv):
    """Times and tip positions (cm) of every stride, in the reference frame; the end error."""
    run = subprocess.run([cli, "process", str(csv), "--json", "--trajectory"], capture_output=True, text=True)
    if run.returncode != 0:
        sys.exit(f"plot_walks: {csv}: accelnav-cli exited {run.returncode}: {run.stderr.strip()}")
    strokes = json.loads(run.stdout)["strokes"]
    t, xyz = [], []
    for s in strokes:
        start = [p - d for p, d in zip(s["position_cm"], s["displacement_cm"])]
        tr = s["trajectory"]
        for k, tk in enumerate(tr["t_s"]):
            t.append(tk)
            xyz.append((start[0] + tr["x_cm"][k], start[1] + tr["y_cm"][k], start[2] + tr["z_cm"][k]))
    return t, xyz, strokes[-1]["position_cm"], len(strokes)


def scaler(values_a, values_b, width, height, equal):
    lo_a, hi_a = min(values_a), max(values_a)
    lo_b, hi_b = min(values_b), max(values_b)
    span_a, span_b = max(hi_a - lo_a, 1e-6), max(hi_b - lo_b, 1e-6)
    sa, sb = (width - 2 * MARGIN) / span_a, (height - 2 * MARGIN) / span_b
    if equal:
        sa = sb = min(sa, sb)
    ox = MARGIN + ((width - 2 * MARGIN) - span_a * sa) / 2
    oy = height - MARGIN - ((height - 2 * MARGIN) - span_b * sb) / 2
    return lambda a, b: (ox + (a - lo_a) * sa, oy - (b - lo_b) * sb), (lo_a, hi_a, lo_b, hi_b)


def panel(x0, y0, title, a, b, equal, label_a, label_b, marks):
    to_px, (lo_a, hi_a, lo_b, hi_b) = scaler(a, b, PANEL_W, PANEL_H, equal)
    pts = " ".join("%.1f,%.1f" % to_px(p, q) for p, q in zip(a, b))
    out = [f'<g transform="translate({x0},{y0})">',
           f'<rect x="0.5" y="0.5" width="{PANEL_W - 1}" height="{PANEL_H - 1}" fill="white" stroke="#bbb"/>',
           f'<text x="{PANEL_W / 2}" y="18" text-anchor="middle" font-size="14">{title}</text>',
           f'<polyline points="{pts}" fill="none" stroke="#1f5fa8" stroke-width="1.2"/>',
           f'<text x="{PANEL_W / 2}" y="{PANEL_H - 8}" text-anchor="middle" font-size="11">{label_a}: '
           f'{lo_a:.0f} to {hi_a:.0f}</text>',
           f'<text x="10" y="{PANEL_H / 2}" font-size="11" transform="rotate(-90 10 {PANEL_H / 2})" '
           f'text-anchor="middle">{label_b}: {lo_b:.0f} to {hi_b:.0f}</text>']
    for (p, q), colour, name in marks:
        x, y = to_px(p, q)
        out.append(f'<circle cx="{x:.1f}" cy="{y:.1f}" r="4" fill="{colour}"/>')
        dy = 16 if name == "end" else -6   # start above, end below: they meet on a closed walk
        out.append(f'<text x="{x + 6:.1f}" y="{y + dy:.1f}" font-size="11" fill="{colour}">{name}</text>')
    out.append("</g>")
    return out


def main():
    repo = pathlib.Path(__file__).resolve().parents[2]
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cli", default=str(repo / "build/ci/app/accelnav-cli"))
    parser.add_argument("-o", "--output", default=str(repo / "resources/screenshots/xio_walks.svg"))
    args = parser.parse_args()
    width, height = 2 * PANEL_W + 30, len(WALKS) * (PANEL_H + 40) + 10
    svg = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" font-family="DejaVu Sans, sans-serif">',
           f'<rect width="{width}" height="{height}" fill="#f6f6f6"/>']
    for row, name in enumerate(WALKS):
        t, xyz, end, strides = walk_path(args.cli, repo / "data/xio-gait" / f"{name}.csv")
        x, y, z = zip(*xyz)
        d3 = 10 * math.sqrt(sum(c * c for c in end))
        dh = 10 * math.hypot(end[0], end[1])
        y0 = 10 + row * (PANEL_H + 40)
        svg.append(f'<text x="15" y="{y0 + 20}" font-size="15" font-weight="bold">{name}.csv, {strides} strides: '
                   f'end {dh:.0f} mm from the start horizontally, {d3:.0f} mm in 3D</text>')
        svg += panel(10, y0 + 30, "top view (cm)", x, y, True, "x", "y",
                     [((x[0], y[0]), "#2a8f2a", "start"), ((x[-1], y[-1]), "#c0392b", "end")])
        svg += panel(20 + PANEL_W, y0 + 30, "height against time", t, z, False, "t s", "z cm",
                     [((t[0], z[0]), "#2a8f2a", "start"), ((t[-1], z[-1]), "#c0392b", "end")])
    svg.append("</svg>")
    pathlib.Path(args.output).write_text("\n".join(svg) + "\n", encoding="utf-8")
    print(f"plot_walks: wrote {args.output}")


if __name__ == "__main__":
    main()
