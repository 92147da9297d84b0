"""The robustness figure of `ehagp tune` (docs/tune.md).

usage: /usr/bin/python3 tools/plot_tune.py OUT_robustness.csv OUT.png

Reads draw,first_ok,first_rms_error_m,tuned_ok,tuned_rms_error_m (one row per
mismatch plant) and draws the RMS error over the draws of the first guess and
of the tuned scenario: a box plot with the draws on it, and the draws paired.
Diverged draws (ok = 0) are counted in the title.
"""
import csv
import os
import sys


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    from figure_setup import figure, save

    first, tuned, bad = [], [], [0, 0]
    with open(argv[1], newline="") as f:
        for row in csv.DictReader(f):
            for i, (key, out) in enumerate((("first", first), ("tuned", tuned))):
                if row[f"{key}_ok"] == "1":
                    out.append(1e6 * float(row[f"{key}_rms_error_m"]))
                else:
                    bad[i] += 1
    fig = figure(6.5, 2.6, left=0.62, right=0.12, bottom=0.45, top=0.3, wspace=0.45)
    ax1, ax2 = fig.subplots(1, 2)
    ax1.boxplot([first, tuned], showfliers=False)
    ax1.set_xticks([1, 2], ["first guess", "tuned"])
    for i, values in enumerate((first, tuned)):
        ax1.plot([i + 1] * len(values), values, ".", alpha=0.5)
    ax1.set_ylabel("RMS tracking error (µm)")
    ax1.set_title(f"{len(first) + bad[0]} mismatch plants; diverged: {bad[0]} → {bad[1]}")
    if len(first) == len(tuned):
        ax2.plot(first, tuned, ".")
        both = first + tuned
        lim = [min(both) * 0.97, max(both) * 1.03] if both else [0, 1]
        ax2.plot(lim, lim, "k--", lw=0.8, label="equal")
        ax2.set_xlim(lim)
        ax2.set_ylim(lim)
        ax2.legend()
    ax2.set_xlabel("first guess RMS (µm)")
    ax2.set_ylabel("tuned RMS (µm)")
    ax2.set_title("the same plant, before and after")
    save(fig, argv[2])
    return 0


if __name__ == "__main__":
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    import figure_setup  # exits 3 without matplotlib (ehagp: "skipped")
    figure_setup.run(main, sys.argv)
