#!/usr/bin/python3
"""Latency histogram of a rig_loop session from its output folder (examples/rig_loop.cpp, docs/rig.md).

Usage: /usr/bin/python3 tools/plot_latency.py DIR [--out OUTDIR]

Reads DIR/timing.csv (one row per tick) and writes OUTDIR/latency_hist.png (default DIR): histograms, on a log
count axis, of the receive-to-send latency, the compute time of step() and the wake-up lateness, each with its
p50/p99/p99.9/max (nearest rank, as rig_loop's latency.md) in the legend.
Exit status 2 if DIR has no timing.csv or it has no rows. Uses Debian's numpy and matplotlib.
"""
import argparse
import math
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

SERIES = [("latency_us", "receive-to-send latency"), ("compute_us", "compute (step)"),
          ("wake_late_us", "wake-up lateness")]


def nearest_rank(sorted_values, q):
    k = min(max(math.ceil(q * len(sorted_values)), 1), len(sorted_values))
    return sorted_values[k - 1]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dir")
    ap.add_argument("--out")
    args = ap.parse_args()
    path = pathlib.Path(args.dir) / "timing.csv"
    if not path.is_file():
        print(f"plot_latency: {path} not found (run rig_loop --out {args.dir} first)", file=sys.stderr)
        return 2
    data = np.genfromtxt(path, delimiter=",", names=True)
    if data.size < 1:
        print(f"plot_latency: {path} has no rows", file=sys.stderr)
        return 2
    data = np.atleast_1d(data)
    out = pathlib.Path(args.out or args.dir)
    out.mkdir(parents=True, exist_ok=True)
    fig, axes = plt.subplots(len(SERIES), 1, figsize=(6.0, 6.5))
    for ax, (column, label) in zip(axes, SERIES):
        v = np.sort(np.maximum(data[column], 0.01))
        stats = ", ".join(f"{name} {nearest_rank(v, q):.1f}" for name, q in
                          [("p50", 0.5), ("p99", 0.99), ("p99.9", 0.999)]) + f", max {v[-1]:.1f} us"
        bins = np.logspace(math.log10(v[0]), math.log10(v[-1] * 1.01 + 0.01), 60)
        ax.hist(v, bins=bins, color="C0")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(f"{label} (us)")
        ax.set_ylabel("ticks")
        ax.set_title(stats, fontsize=8)
    fig.suptitle(f"rig_loop, {len(data)} ticks", fontsize=9)
    fig.tight_layout()
    fig.savefig(out / "latency_hist.png", dpi=120)
    print(f"plot_latency: wrote {out / 'latency_hist.png'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
