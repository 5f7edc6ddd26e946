#!/usr/bin/python3
"""Speed against accuracy charts of an `svo study` run (Debian's python3-matplotlib).

Usage: tools/plot_study.py STUDY.json OUT_DIR [--metric mean_relative_error]

For every part the study measured (indirect-diffuse, ao, direct, total, ...), draws the frame
time (x, log) against the error of that part (y, log), one colour per family (the study names
the family of each configuration: the store and octree depth by default), the Pareto front
(no other configuration is both faster and more accurate) as a line, and a label on each
configuration of the front. Writes OUT_DIR/chart-<part>.png and prints their paths.
"""
import argparse
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

METRIC_NAMES = {
    "mean_relative_error": "mean relative error",
    "relative_rmse": "relative RMSE",
    "relative_error_of_mean": "|relative error of the mean|",
}


def pareto(points):
    """Indices of the points no other point beats on both time and error (lower is better)."""
    order = sorted(range(len(points)), key=lambda i: (points[i][0], points[i][1]))
    front, best = [], math.inf
    for i in order:
        if points[i][1] < best:
            front.append(i)
            best = points[i][1]
    return front


def chart(configs, part, metric, out_path, title):
    rows = []
    for c in configs:
        err = c.get("errors", {}).get(part)
        t = c.get("frame_ms")
        if err is None or t is None or metric not in err:
            continue
        e = abs(err[metric])
        if t <= 0 or e <= 0 or not math.isfinite(e):
            continue
        rows.append((t, e, c.get("family", "all"), c.get("label", c.get("id", "?"))))
    if not rows:
        return False
    families = sorted({r[2] for r in rows})
    cmap = plt.get_cmap("viridis" if len(families) > 10 else "tab10")
    colours = {f: cmap(i / max(1, len(families) - 1) if len(families) > 10 else i)
               for i, f in enumerate(families)}
    fig, ax = plt.subplots(figsize=(8.5, 6), dpi=110)
    for f in families:
        xs = [r[0] for r in rows if r[2] == f]
        ys = [r[1] for r in rows if r[2] == f]
        ax.scatter(xs, ys, s=36, color=colours[f], label=f, alpha=0.85, edgecolors="none")
    front = pareto([(r[0], r[1]) for r in rows])
    fx = [rows[i][0] for i in front]
    fy = [rows[i][1] for i in front]
    ax.plot(fx, fy, color="black", linewidth=1.2, linestyle="--", label="Pareto front",
            drawstyle="steps-post")
    ax.scatter(fx, fy, s=90, facecolors="none", edgecolors="black", linewidths=1.2)
    for i in front:
        ax.annotate(rows[i][3], (rows[i][0], rows[i][1]), textcoords="offset points",
                    xytext=(6, 4), fontsize=7.5)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("frame time (ms, log)")
    ax.set_ylabel(METRIC_NAMES.get(metric, metric) + " of " + part + " (log)")
    ax.set_title(title)
    ax.grid(True, which="both", alpha=0.25)
    ax.legend(fontsize=8, loc="best", framealpha=0.9)
    fig.tight_layout()
    fig.savefig(out_path)
    plt.close(fig)
    return True


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("study", help="study.json written by svo study")
    ap.add_argument("out_dir", help="folder for the charts")
    ap.add_argument("--metric", default="mean_relative_error", choices=sorted(METRIC_NAMES))
    args = ap.parse_args()
    try:
        with open(args.study) as f:
            study = json.load(f)
    except (OSError, ValueError) as e:
        sys.exit(f"plot_study: {args.study}: {e}")
    configs = [c for c in study.get("configurations", []) if not c.get("error")]
    parts = sorted({p for c in configs for p in c.get("errors", {})})
    os.makedirs(args.out_dir, exist_ok=True)
    written = 0
    for part in parts:
        path = os.path.join(args.out_dir, f"chart-{part}.png")
        title = (f"{study.get('scene', 'scene')}: {part}, {len(configs)} configurations "
                 f"({study.get('renderer', '')})")
        if chart(configs, part, args.metric, path, title):
            print(path)
            written += 1
    if written == 0:
        sys.exit(f"plot_study: {args.study}: no configuration with a time and an error to plot")


if __name__ == "__main__":
    main()
