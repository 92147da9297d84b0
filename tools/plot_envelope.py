#!/usr/bin/python3
"""The tracking Bode plot of an envelope study (`ehagp envelope`, docs/envelope.md).

Usage: /usr/bin/python3 tools/plot_envelope.py ENVELOPE.csv OUT.png|pdf

Left: the steady-state RMS error (second half of each run) against the cosine's frequency, log-log, one line per
controller and amplitude (solid 50 %, dashed 10 % of A_max(f)); the envelope A_max(f) = min v_max / (2 pi f) is the
thick grey line, and 10 % and 2 % of the amplitudes used the thin grey ones (the issue's bounds). A run that
diverged is a cross at the top of the axes; a flagged run (inaccurate, chatters, saturates) an open marker.
Right: the same error on the two smoothed steps. Exit status 2 for a missing or empty file; 3 without matplotlib.
"""
import csv
import os
import pathlib
import sys

COLORS = ["C3", "C0", "0.45", "C2", "C1", "C4", "C5"]


def number(text):
    return float(text) if text else float("nan")


def main(argv):
    if len(argv) != 3:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    path, out = pathlib.Path(argv[1]), argv[2]
    if not path.is_file():
        print(f"plot_envelope.py: {path}: no such file", file=sys.stderr)
        return 2
    with path.open(newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        print(f"plot_envelope.py: {path}: no runs", file=sys.stderr)
        return 2
    from figure_setup import figure, np, save

    controllers = list(dict.fromkeys(r["controller"] for r in rows))
    cosines = [r for r in rows if r["kind"] == "cosine"]
    steps = [r for r in rows if r["kind"] == "step"]
    fig = figure(7.0, 3.9, left=0.6, right=0.12, bottom=1.25, top=0.3, wspace=0.3)
    ax, axs = fig.subplots(1, 2, gridspec_kw={"width_ratios": [3, 1]})
    freqs = np.array(sorted({number(r["frequency_hz"]) for r in cosines}))
    a_max = {number(r["frequency_hz"]): number(r["amplitude_max_m"]) for r in cosines}
    grid = np.geomspace(freqs.min() / 1.5, freqs.max() * 1.5, 100) if freqs.size else np.empty(0)
    if freqs.size:
        v = a_max[freqs[0]] * freqs[0]  # A_max f is constant: v_max / 2 pi
        ax.plot(grid, 1e3 * v / grid, color="0.6", lw=2.5, label="envelope A_max(f)")
        fractions = sorted({number(r["fraction"]) for r in cosines})
        for share, style in ((0.10, ":"), (0.02, "-.")):
            for fr in fractions:
                ax.plot(grid, 1e3 * share * fr * v / grid, color="0.75", lw=0.6, ls=style)
        ax.plot([], [], color="0.75", lw=0.6, ls=":", label="10 % of A")
        ax.plot([], [], color="0.75", lw=0.6, ls="-.", label="2 % of A")
    top = max([number(r["amplitude_m"]) for r in rows] + [1e-9]) * 1e3 * 3
    for i, c in enumerate(controllers):
        color = COLORS[i % len(COLORS)]
        for fr, ls in ((0.5, "-"), (0.1, "--")):
            sel = sorted((r for r in cosines if r["controller"] == c and abs(number(r["fraction"]) - fr) < 1e-9),
                         key=lambda r: number(r["frequency_hz"]))
            if not sel:
                continue
            f = np.array([number(r["frequency_hz"]) for r in sel])
            e = np.array([1e3 * number(r["rms_error_second_half_m"]) for r in sel])
            diverged = np.array([r["status"].startswith("diverged") for r in sel])
            flagged = np.array([r["status"].startswith("completed, ") for r in sel])
            e_line = np.where(diverged, np.nan, e)
            ax.plot(f, e_line, color=color, ls=ls, marker="o", ms=3, label=f"{c}, {fr:.0%} A_max")
            if flagged.any():
                ax.plot(f[flagged], e[flagged], ls="none", marker="o", ms=6, mfc="none", mec=color)
            if diverged.any():
                ax.plot(f[diverged], np.full(diverged.sum(), top), ls="none", marker="x", color=color)
        sel = [r for r in steps if r["controller"] == c]
        for j, r in enumerate(sel):
            e = 1e3 * number(r["rms_error_second_half_m"])
            if r["status"].startswith("diverged"):
                axs.plot(j + 0.1 * i, top, marker="x", color=color)
            else:
                axs.plot(j + 0.1 * i, e, marker="o", ms=4, color=color, mfc="none" if r["status"] != "completed" else color)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("cosine frequency f (Hz)")
    ax.set_ylabel("steady-state RMS error (mm)")
    ax.set_title("tracking Bode plot: x_d = A (1 - cos 2 pi f t)")
    ax.grid(True, which="both", lw=0.3, alpha=0.5)
    # Below both panels: inside, it would hide the lowest curves (a good controller's).
    handles, labels = ax.get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=4, fontsize=6, frameon=False)
    step_labels = list(dict.fromkeys(r["point"] for r in steps))
    axs.set_xticks(range(len(step_labels)), [s.replace("step ", "") for s in step_labels], rotation=20)
    axs.set_yscale("log")
    axs.set_xlim(-0.5, len(step_labels) - 0.5 + 0.1 * len(controllers))
    axs.set_title("smoothed steps")
    axs.grid(True, which="both", lw=0.3, alpha=0.5)
    save(fig, out)
    return 0


if __name__ == "__main__":
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    import figure_setup  # exits 3 without matplotlib (ehagp: "skipped")
    figure_setup.run(main, sys.argv)
