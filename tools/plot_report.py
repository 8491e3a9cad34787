#!/usr/bin/python3
"""Plots of texmap's error-against-run-time report, drawn from its CSV alone.

    tools/plot_report.py out/report/report.csv [--out DIR]

Writes into DIR (default: the CSV's folder):
  error_vs_time_<scene>.png  per scene: RMSE (log) against median GPU time (log), one series per
                             knob (and sub-series, e.g. the lecture's lookup vs the hardware's),
                             the time's quartiles as bars, the Pareto front (resolved points
                             only) drawn and labelled, the truth's own error (half its samples
                             per axis against all) as a dashed line and the resolution limit
                             (2x it) as a dotted one, unresolved points (the CSV's resolved = 0:
                             RMSE under that limit) drawn hollow and grey and listed apart under
                             the plot; knobs drawn at a smaller size (anisotropy) get their own
                             panel.
  error_vs_distance.png      RMSE against the distance from the origin (1 to 1e7), naive vs
                             rebased, for the noise and stripes scenes.

It uses Debian's python3-matplotlib (Agg backend: no display needed). Run it with /usr/bin/python3
(the Debian interpreter that package installs into).
"""
import argparse
import csv
import math
import os
import sys
from collections import OrderedDict, defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

DISTANCE_KNOBS = ("noise distance", "stripes distance")
MARKERS = "osD^v<>phX*"


def read_rows(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows or "rmse_255" not in rows[0]:
        sys.exit(f"{path}: not a texmap report CSV")
    for r in rows:
        for key in ("gpu_ms", "gpu_ms_q1", "gpu_ms_q3", "rmse_255", "x", "conv_rmse_255",
                    "truth_rmse_255"):
            r[key] = float(r[key]) if r.get(key) not in (None, "") else math.nan
        r["pixels"] = int(r["width"]) * int(r["height"])
    return rows


def series_name(r):
    name = r["knob"] + (f" ({r['group']})" if r["group"] else "")
    # A knob whose points are measured against their own setting's truth (Hermite vs quintic)
    # is not on the same scale as the rest: said in its legend entry, drawn hollow.
    return name + (" [own truth]" if r["truth"] == "own" else "")


def knob_styles(rows):
    """A marker per series, the same in every scene's plot, and a colour per series within one
    scene (tab10's ten well-separated colours: a scene has at most ten series)."""
    names = list(OrderedDict.fromkeys(series_name(r) for r in rows))
    markers = {n: MARKERS[i % len(MARKERS)] for i, n in enumerate(names)}
    cmap = plt.get_cmap("tab10")

    def styles(scene_rows):
        mine = list(OrderedDict.fromkeys(series_name(r) for r in scene_rows))
        return {n: (cmap(i % 10), markers[n]) for i, n in enumerate(mine)}
    return styles


def positive(v, floor=1e-3):
    return max(v, floor) if not math.isnan(v) else floor


def draw_series(ax, rows, styles):
    groups = OrderedDict()
    for r in rows:
        groups.setdefault(series_name(r), []).append(r)
    for name, points in groups.items():
        points.sort(key=lambda r: r["x"])  # in the knob's own order: the line is its curve
        colour, marker = styles[name]
        own = points[0]["truth"] == "own"
        xs = [r["gpu_ms"] for r in points]
        ys = [positive(r["rmse_255"]) for r in points]
        err = [[r["gpu_ms"] - r["gpu_ms_q1"] for r in points],
               [r["gpu_ms_q3"] - r["gpu_ms"] for r in points]]
        ax.errorbar(xs, ys, xerr=err, color=colour, marker=marker, markersize=6,
                    linewidth=1.2, linestyle=":" if own else "-", alpha=0.9, capsize=2,
                    markerfacecolor="none" if own else colour, label=name)
        # Unresolved points: the truth cannot tell their error from its own; a grey hollow
        # marker over the series' own.
        lost = [r for r in points if unresolved(r)]
        if lost:
            ax.scatter([r["gpu_ms"] for r in lost], [positive(r["rmse_255"]) for r in lost],
                       s=70, marker=marker, facecolors="white", edgecolors="grey",
                       linewidths=1.2, zorder=4, label="unresolved (under 2x the truth's error)")


def unresolved(r):
    return r.get("resolved") != "1"


def unresolved_lines(rows):
    """The unresolved points, listed apart under the plot."""
    return [f"-  {r['knob']} = {r['setting']}: {r['gpu_ms']:.3g} ms, RMSE {r['rmse_255']:.3g}"
            f" (truth's own {r['truth_rmse_255']:.2g})"
            for r in sorted((r for r in rows if unresolved(r)), key=lambda r: r["gpu_ms"])]


def draw_pareto(ax, rows):
    """The front as a staircase with numbered rings; returns the numbered list's lines."""
    front = sorted((r for r in rows if r.get("pareto") == "1"), key=lambda r: r["gpu_ms"])
    if not front:
        return []
    xs = [r["gpu_ms"] for r in front]
    ys = [positive(r["rmse_255"]) for r in front]
    ax.step(xs, ys, where="post", color="black", linewidth=2.5, alpha=0.3, zorder=0,
            label="Pareto front")
    ax.scatter(xs, ys, s=170, facecolors="none", edgecolors="black", linewidths=1.5, zorder=5)
    lines = []
    for i, r in enumerate(front, 1):
        ax.annotate(str(i), (r["gpu_ms"], positive(r["rmse_255"])), textcoords="offset points",
                    xytext=(7, 7), fontsize=9, fontweight="bold", zorder=6,
                    bbox=dict(boxstyle="round,pad=0.15", fc="white", ec="none", alpha=0.8))
        lines.append(f"{i}  {r['knob']} = {r['setting']}: "
                     f"{r['gpu_ms']:.3g} ms, RMSE {r['rmse_255']:.3g}")
    return lines


def draw_convergence(ax, rows):
    conv = [r for r in rows if r["truth"] == "fixed" and not math.isnan(r["conv_rmse_255"])]
    if conv:
        e, k = conv[0]["conv_rmse_255"], int(conv[0]["truth_k"])
        ax.axhline(positive(e), color="grey", linestyle="--", linewidth=1,
                   label=f"truth's own error ({k // 2}x{k // 2} of its samples vs "
                         f"{k}x{k}: {e:.2g})")
        ax.axhline(positive(2 * e), color="grey", linestyle=":", linewidth=1,
                   label=f"resolved above 2x that ({2 * e:.2g})")


def log_limits(ax, values, axis):
    """Log limits with a margin, so that a flat series is not drawn on the frame's edge."""
    values = [v for v in values if v > 0 and not math.isnan(v)]
    if not values:
        return
    lo, hi = min(values), max(values)
    if hi / lo < 10:
        mid = math.sqrt(lo * hi)
        lo, hi = mid / 4, mid * 4
    (ax.set_xlim if axis == "x" else ax.set_ylim)(lo / 1.6, hi * 1.6)


def save_small(fig, path, **kwargs):
    """Saves a PNG of at most 256 colours (a plot has few): a third of the RGB file's size, so
    the plots can sit in the repository (docs/report/). Pillow comes with python3-matplotlib."""
    fig.savefig(path, dpi=90, **kwargs)
    try:
        from PIL import Image
    except ImportError:
        return
    with Image.open(path) as image:
        small = image.convert("RGB").quantize(colors=256, method=Image.Quantize.MEDIANCUT)
    small.save(path, optimize=True)


def scene_plot(scene, rows, knob_style, out_dir):
    styles = knob_style(rows)
    main_pixels = max(r["pixels"] for r in rows)
    main = [r for r in rows if r["pixels"] == main_pixels]
    small = [r for r in rows if r["pixels"] != main_pixels]
    panels = [(main, f"{main[0]['width']}x{main[0]['height']}")]
    if small:
        panels.append((small, f"{small[0]['width']}x{small[0]['height']}"))
    fig, axes = plt.subplots(1, len(panels), figsize=(8.6 + 3.6 * (len(panels) - 1), 5.6),
                             squeeze=False, gridspec_kw={"width_ratios": [2.3, 1][:len(panels)]})
    front_lines = []
    lost_lines = unresolved_lines([r for r in main if r["truth"] in ("fixed", "finest")])
    handles, labels = [], []
    for ax, (points, size) in zip(axes[0], panels):
        draw_series(ax, points, styles)
        if points is main:
            front_lines = draw_pareto(ax, points)
        draw_convergence(ax, points)
        ax.set_xscale("log")
        ax.set_yscale("log")
        log_limits(ax, [r["gpu_ms"] for r in points], "x")
        log_limits(ax, [positive(r["rmse_255"]) for r in points] +
                   [2 * r["conv_rmse_255"] for r in points if r["truth"] == "fixed"], "y")
        ax.set_xlabel(f"GPU ms per frame at {size} (median; bars: quartiles)" if points is main
                      else f"GPU ms per frame at {size}")
        ax.grid(True, which="both", alpha=0.25)
        for h, l in zip(*ax.get_legend_handles_labels()):
            if l not in labels:
                handles.append(h)
                labels.append(l)
    axes[0][0].set_ylabel("RMSE against the truth (1/255, sRGB)")
    axes[0][0].set_title(f"{scene}: error against GPU time",
                         fontsize=11)
    if small:
        axes[0][1].set_title("drawn smaller (anisotropy)", fontsize=10)
    # The legend right of the axes and the front's numbered list below them, never over the
    # points.
    fig.tight_layout()
    legend = fig.legend(handles, labels, loc="upper left", bbox_to_anchor=(1.0, 0.97),
                        fontsize=8, frameon=False)
    text = "Pareto front (ringed, numbered; resolved points only):\n" + "\n".join(front_lines)
    if lost_lines:
        text += ("\n\nUnresolved (RMSE under 2x the truth's own error: on no front):\n" +
                 "\n".join(lost_lines))
    front_text = fig.text(0.06, -0.01, text, va="top", ha="left", fontsize=8, family="monospace")
    path = os.path.join(out_dir, f"error_vs_time_{scene}.png")
    save_small(fig, path, bbox_inches="tight", bbox_extra_artists=[legend, front_text])
    plt.close(fig)
    return path


def distance_plot(rows, out_dir):
    knobs = [k for k in DISTANCE_KNOBS if any(r["knob"] == k for r in rows)]
    if not knobs:
        return None
    fig, axes = plt.subplots(1, len(knobs), figsize=(6.2 * len(knobs), 5.4), squeeze=False,
                             gridspec_kw={"width_ratios": [1] * len(knobs)})
    cmap = plt.get_cmap("tab10")
    floor = 1e-4
    for ax, knob in zip(axes[0], knobs):
        lines = defaultdict(list)
        for r in rows:
            if r["knob"] == knob:
                lines[(r["scene"], r["group"])].append(r)
        scenes = list(OrderedDict.fromkeys(s for s, _ in sorted(lines)))
        for (scene, group), points in sorted(lines.items()):
            points.sort(key=lambda r: r["x"])
            naive = group != "rebased"
            ax.plot([r["x"] for r in points], [positive(r["rmse_255"], floor) for r in points],
                    color=cmap(scenes.index(scene) % 10), linestyle="--" if naive else "-",
                    marker="x" if naive else "o", markersize=6 if naive else 4,
                    linewidth=1.6 if naive else 1.2, alpha=0.95 if naive else 0.6)
            lost = [r for r in points if unresolved(r)]
            ax.scatter([r["x"] for r in lost], [positive(r["rmse_255"], floor) for r in lost],
                       s=60, marker="s", facecolors="none", edgecolors="grey", zorder=4)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("distance from the origin")
        ax.set_title(knob + (": the noise's offset" if knob.startswith("noise")
                             else ": the whole scene moved"), fontsize=11)
        ax.grid(True, which="both", alpha=0.25)
        # One legend entry per scene (its colour) and one per style, below the axes.
        handles = [plt.Line2D([], [], color=cmap(i % 10), linewidth=3) for i in range(len(scenes))]
        handles += [plt.Line2D([], [], color="black", linestyle="--", marker="x"),
                    plt.Line2D([], [], color="black", linestyle="-", marker="o", alpha=0.6),
                    plt.Line2D([], [], color="grey", linestyle="none", marker="s",
                               markerfacecolor="none")]
        labels = scenes + ["naive (float32)", "rebased / camera-relative",
                           "unresolved: under 2x the truth's float32 rounding"]
        ax.legend(handles, labels, fontsize=8, ncol=3, loc="upper center",
                  bbox_to_anchor=(0.5, -0.13), frameon=False)
    axes[0][0].set_ylabel(f"RMSE at the same samples (1/255 sRGB; 0 drawn at {floor:g})",
                          fontsize=9)
    fig.suptitle("Precision far from the origin at fixed quality: naive float32 (dashed) "
                 "vs rebased (solid)", fontsize=11)
    fig.tight_layout()
    path = os.path.join(out_dir, "error_vs_distance.png")
    save_small(fig, path, bbox_inches="tight")
    plt.close(fig)
    return path


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("csv")
    parser.add_argument("--out", help="output folder (default: the CSV's folder)")
    args = parser.parse_args()
    rows = read_rows(args.csv)
    out_dir = args.out or os.path.dirname(os.path.abspath(args.csv))
    os.makedirs(out_dir, exist_ok=True)
    styles = knob_styles([r for r in rows if r["knob"] not in DISTANCE_KNOBS])
    by_scene = OrderedDict()
    for r in rows:
        if r["knob"] not in DISTANCE_KNOBS:
            by_scene.setdefault(r["scene"], []).append(r)
    written = [scene_plot(s, points, styles, out_dir) for s, points in by_scene.items()]
    written.append(distance_plot(rows, out_dir))
    for path in written:
        if path:
            print("wrote", path)


if __name__ == "__main__":
    main()
