#!/usr/bin/python3
"""Figures of a sweep from its output folder (`ehagp sweep` or `ehagp sweep-merge`).

Usage: /usr/bin/python3 tools/plot_sweep.py DIR [--out OUTDIR] [--metric rms_error_m] [--ehagp PATH]

Reads DIR/runs.csv and writes into OUTDIR (default DIR):
  box_<metric>.png            box plots of the metric per controller over the completed runs (status ok);
                              with grid axes, one group of boxes per value of the first grid axis
  heatmap_<metric>_<ctrl>.png for two or more grid axes: the median of the metric over the first two grid
                              axes (other axes and samples pooled), one figure per controller
Axis labels, units and scales come from the metrics schema (`ehagp schema --json`, tools/record_schema.py): a
metric with a table label is drawn in its shown unit (errors in mm); a grid axis is labelled by its field's doc
(`ehagp config --dump`) and the unit its key ends in (metres in mm or µm when small), the key below it. The box
plot has one panel per controller with its own y-scale; above a box, "n/m" counts its runs that did not complete.
Exit status 2 if DIR has no runs.csv. Uses Debian's numpy and matplotlib.
"""
import argparse
import csv
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.colors as mcolors  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import record_schema  # noqa: E402  (tools/record_schema.py: `ehagp schema --json`)
from run_logs import kind_label, kind_style  # noqa: E402  (the controller-kind table)

METRICS = {}  # name -> field of the metrics schema, filled in main()
SCENARIO_DOCS = {}  # section.key -> doc of the scenario field (`ehagp config --dump`), filled in main()

plt.rcParams.update({"font.size": 8, "axes.labelsize": 8, "legend.fontsize": 7, "xtick.labelsize": 7,
                     "ytick.labelsize": 7, "axes.linewidth": 0.6})


def load(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    grid = [c[len("grid:"):] for c in (rows[0].keys() if rows else []) if c.startswith("grid:")]
    return rows, grid


def order(values):
    """Values in first-seen order (the sweep's order)."""
    return list(dict.fromkeys(values))


def scaled(metric):
    """The scale and axis label of a metric: from the schema when it has a label, else its name and SI unit."""
    field = METRICS.get(metric)
    if field is None:
        return 1.0, metric
    if field["label"]:
        return field["shown_scale"], record_schema.head(field)
    return 1.0, f"{metric} ({field['unit']})" if field["unit"] not in ("", "1") else metric


def values(rows, metric, scale):
    v = np.array([float(r[metric]) for r in rows if r["status"] == "ok" and r[metric] not in ("", "nan")])
    return v[np.isfinite(v)] * scale


def use_log(data):
    flat = np.concatenate([d for d in data if d.size]) if any(d.size for d in data) else np.array([])
    flat = flat[flat > 0]
    return flat.size > 0 and flat.max() / flat.min() > 100


UNITS = {"m": "m", "s": "s", "hz": "Hz", "kg": "kg", "Pa": "Pa", "V": "V"}  # a scenario key's unit suffix
SMALLER = ((1e-3, "µm", 1e6), (1.0, "mm", 1e3))  # metres shown in the first unit whose bound exceeds every value


def grid_axis(key, values):
    """The axis label of a grid key and its tick labels: the field's doc from `ehagp config --dump` with the unit
    its key ends in (metres in mm or µm when the values are small), and the key itself below in brackets."""
    doc = SCENARIO_DOCS.get(key, "")
    suffix = key.rsplit("_", 1)[-1] if "_" in key else ""
    unit = UNITS.get(suffix, "")
    parts = [part for part in doc.split(", ")]
    description = ", ".join(parts[:parts.index(unit)] if unit in parts else parts[:1]) or key
    numbers = []
    for v in values:
        try:
            numbers.append(float(v))
        except ValueError:
            numbers = None
            break
    scale = 1.0
    if unit == "m" and numbers:
        biggest = max(abs(v) for v in numbers)
        for bound, shown, factor in SMALLER:
            if biggest < bound:
                unit, scale = shown, factor
                break
    ticks = [f"{scale * v:g}" for v in numbers] if numbers else list(values)
    return f"{description}" + (f" ({unit})" if unit else "") + f"\n[{key}]", ticks


def box_plot(rows, grid, metric, out):
    """One panel per controller (its own y-scale, so every box shows), one box per value of the first grid axis;
    above each box the count of its runs that did not complete (diverged or failed) out of all."""
    scale, label = scaled(metric)
    controllers = order(r["controller"] for r in rows)
    groups = order(r["grid:" + grid[0]] for r in rows) if grid else [None]
    fig, axes = plt.subplots(len(controllers), 1, sharex=True, squeeze=False,
                             figsize=(min(7.2, max(3.5, 0.6 * len(groups) + 1.8)), 0.9 + 1.5 * len(controllers)))
    for ax, c in zip(axes[:, 0], controllers):
        data = []
        for gi, g in enumerate(groups):
            sel = [r for r in rows if r["controller"] == c and (g is None or r["grid:" + grid[0]] == g)]
            data.append(values(sel, metric, scale))
            bad = sum(r["status"] != "ok" for r in sel)
            if bad:
                ax.annotate(f"{bad}/{len(sel)} \u2717", (gi, 1.0), xycoords=("data", "axes fraction"), xytext=(0, 1),
                            textcoords="offset points", ha="center", va="bottom", fontsize=6, color="C3")
        shown = [(gi, d) for gi, d in enumerate(data) if d.size]
        if shown:
            ax.boxplot([d for _, d in shown], positions=[gi for gi, _ in shown], widths=0.55, patch_artist=True,
                       showfliers=True, flierprops=dict(markersize=2, markeredgewidth=0.5),
                       medianprops=dict(color="k", lw=1.0), whiskerprops=dict(lw=0.7), capprops=dict(lw=0.7),
                       boxprops=dict(facecolor=kind_style(c)["color"], alpha=0.6, lw=0.6))
        if use_log(data):
            ax.set_yscale("log")
        ax.set_ylabel(f"{kind_label(c)}\n{label}", fontsize=7)
        ax.grid(axis="y", lw=0.3, alpha=0.5)
    bottom = axes[-1, 0]
    bottom.set_xlim(-0.6, len(groups) - 0.4)
    bottom.set_xticks(range(len(groups)) if grid else [])
    if grid:
        axis_label, ticks = grid_axis(grid[0], groups)
        bottom.set_xticklabels(ticks)
        bottom.set_xlabel(axis_label)
    if any(r["status"] != "ok" for r in rows):
        fig.text(0.01, 0.005, "n/m \u2717: n of the m runs of that box did not complete (diverged or failed)",
                 fontsize=6, color="C3", va="bottom")
    fig.tight_layout(rect=(0, 0.03, 1, 1))
    path = out / f"box_{metric}.png"
    fig.savefig(path, dpi=150)
    plt.close(fig)
    return path


def heat_maps(rows, grid, metric, out):
    scale, label = scaled(metric)
    xs = order(r["grid:" + grid[1]] for r in rows)
    ys = order(r["grid:" + grid[0]] for r in rows)
    paths = []
    for c in order(r["controller"] for r in rows):
        z = np.full((len(ys), len(xs)), np.nan)
        for i, y in enumerate(ys):
            for j, x in enumerate(xs):
                sel = [r for r in rows if r["controller"] == c and r["grid:" + grid[0]] == y and r["grid:" + grid[1]] == x]
                v = values(sel, metric, scale)
                if v.size:
                    z[i, j] = np.median(v)
        finite = z[np.isfinite(z)]
        norm = None
        if finite.size and finite.min() > 0 and finite.max() / finite.min() > 10:
            norm = mcolors.LogNorm(finite.min(), finite.max())
        fig, ax = plt.subplots(figsize=(0.55 * len(xs) + 2.0, 0.4 * len(ys) + 1.2))
        im = ax.imshow(z, cmap="viridis", norm=norm, aspect="auto", origin="lower")
        for i in range(len(ys)):
            for j in range(len(xs)):
                text = "div." if not np.isfinite(z[i, j]) else f"{z[i, j]:.3g}"
                ax.text(j, i, text, ha="center", va="center", fontsize=6,
                        color="w" if np.isfinite(z[i, j]) and im.norm(z[i, j]) < 0.5 else "k")
        x_label, x_ticks = grid_axis(grid[1], xs)
        y_label, y_ticks = grid_axis(grid[0], ys)
        ax.set_xticks(range(len(xs)))
        ax.set_xticklabels(x_ticks)
        ax.set_yticks(range(len(ys)))
        ax.set_yticklabels(y_ticks)
        ax.set_xlabel(x_label)
        ax.set_ylabel(y_label)
        ax.set_title(f"{kind_label(c)}: median {label}", fontsize=8)
        fig.colorbar(im, ax=ax, fraction=0.05)
        fig.tight_layout()
        path = out / f"heatmap_{metric}_{c}.png"
        fig.savefig(path, dpi=150)
        plt.close(fig)
        paths.append(path)
    return paths


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("dir", type=pathlib.Path)
    p.add_argument("--out", type=pathlib.Path)
    p.add_argument("--metric", default="rms_error_m")
    p.add_argument("--ehagp", help="the ehagp program whose schema names the metrics (default: $EHAGP, else "
                                   "build/release/bin/ehagp)")
    a = p.parse_args()
    METRICS.update(record_schema.by_name(record_schema.load(a.ehagp)["metrics"]))
    SCENARIO_DOCS.update(record_schema.scenario_docs(a.ehagp))
    numeric = [n for n, f in METRICS.items() if f["format"] in ("number", "count")]
    if a.metric not in numeric:
        print(f"plot_sweep: --metric {a.metric} is not a metric: allowed are {', '.join(numeric)}", file=sys.stderr)
        return 2
    runs = a.dir / "runs.csv"
    if not runs.is_file():
        print(f"plot_sweep: {runs} not found: give the folder of `ehagp sweep --out DIR`", file=sys.stderr)
        return 2
    rows, grid = load(runs)
    if not rows:
        print(f"plot_sweep: {runs} has no runs", file=sys.stderr)
        return 2
    if a.metric not in rows[0]:
        print(f"plot_sweep: {runs} has no column {a.metric}", file=sys.stderr)
        return 2
    out = a.out or a.dir
    out.mkdir(parents=True, exist_ok=True)
    paths = [box_plot(rows, grid, a.metric, out)]
    if len(grid) >= 2:
        paths += heat_maps(rows, grid, a.metric, out)
    for path in paths:
        print(f"plot_sweep: wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
