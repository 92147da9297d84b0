#!/usr/bin/python3
"""The paper's Figures 2 and 3 from output folders of `ehagp compare`, drawn by one process per processor.

Usage: /usr/bin/python3 tools/plot_figures.py DIR... [--out OUTDIR] [--zoom T0] [--pdf] [--wait-fd FD [--columns-fd FD]]

Each DIR holds <controller>/log.csv and <controller>/metrics.json for any of the controller kinds (ehagp schema --json). Writes into
OUTDIR (default DIR; --out only with one DIR), each as .png (and .pdf with --pdf), the figures shared among this
process and forked copies of it, one per processor:
  fig2a_tracking     true position x of each controller, and the reference xd on top (dashed), vs t
  fig2b_control      control voltage u of each controller vs t
  fig3a_error        tracking error e vs t, one panel per controller
  fig3b_disturbance  SMC+GPR only: true d and the GP estimate d_hat over the run (top) and over a 2 s window from T0
                     (default 10 s, middle; the window is shaded in the top panel), and d_hat - d against
                     +- 2 sigma_d (bottom); the band is drawn and in the legend of a panel only where it is visible
A diverged run is marked by a dotted vertical line and "diverged at t = ..." in the legend; the y-limits of the
shared panels come from the runs that did not diverge. Exit status 2 if a DIR holds no log.csv, 3 without
matplotlib (tools/figure_setup.py). Uses Debian's numpy and matplotlib.
"""
import figure_setup  # noqa: I100  (first: silent on a signal until told to draw, with --wait-fd; exits 3 without matplotlib)
import argparse  # noqa: I100
import functools
import pathlib
import sys

from figure_setup import figure, set_ylim
import matplotlib
import numpy as np
from run_logs import RunError, controller_kinds, diverged, kind_style, load_run, read_column_file, readable

COLUMNS = ("t", "x", "xd", "u", "e", "d_true", "d_hat", "sigma_d")  # the log columns drawn (log.schema.json)
REFERENCE = dict(color="k", lw=0.9, ls=(0, (4, 2)), zorder=5)  # dashed, on top of the runs that track it
WIDTH = 3.5  # in, one paper column
ZOOM_S = 2.0  # length of the window of fig3b's second panel
VISIBLE = 0.01  # a band narrower than this share of its panel's height cannot be seen
REUSED = 0.55  # a figure drawn on the reused axes of the previous one of its layout, in its weight (CPU, round five)
# Titles at the top of their axes, not placed by a search over the tick labels above them at each draw (about 7 % of the
# drawing time): the only titles here are the insets', whose log y-axes have no offset text to dodge.
matplotlib.rcParams["axes.titley"] = 1.0


def load(folder, fed):
    """Runs in a compare folder, in compare's order: dicts with name, label, style, log, metrics (run_logs); a run's
    columns from fed (name -> its values from run_logs.read_column_file) when it is there, else from its log.csv."""
    runs = []
    for name in controller_kinds():
        if (folder / name / "log.csv").is_file():
            run = load_run(folder / name, COLUMNS, fed=fed.get(name))
            run["style"] = kind_style(name)
            runs.append(run)
    return runs


def mark_divergence(ax, run):
    if diverged(run):
        ax.axvline(run["metrics"]["diverged_time_s"], color=run["style"]["color"], lw=0.7, ls=":")


def shared_ylim(ax, runs, key, scale=1.0, extra=()):
    """y-limits over extra and the runs that did not diverge, or if all did, their readable rows."""
    arrays = [scale * r["log"][key] for r in runs if not diverged(r)]
    set_ylim(ax, list(extra) + (arrays or [scale * r["log"][key][readable(r)] for r in runs]))


def divergence_inset(ax, run, values, ylabel):
    """The whole of a diverged run on its own time range, |values| on a log scale."""
    inset = ax.inset_axes([0.3, 0.14, 0.38, 0.5])
    inset.semilogy(run["log"]["t"], np.abs(values), **run["style"])
    inset.set_xlim(0.0, run["log"]["t"][-1])
    inset.set_title(f"{ylabel} vs t (s), whole run", fontsize=6, pad=2)
    inset.locator_params(axis="x", nbins=4)
    inset.tick_params(labelsize=6)


def time_axis(ax, runs):
    ax.set_xlim(0.0, max(r["log"]["t"][-1] for r in runs))
    ax.set_xlabel("t (s)")


def save(fig, path):
    """The figure, every limit set, written (figure_setup.save) once its axes are settled (figure_setup.settle_axes)."""
    figure_setup.settle_axes(fig)
    figure_setup.save(fig, path)


def panels(rows, height, sharex=False, **margins):
    """A figure WIDTH x height of rows panels one above the other, placed by fixed margins (figure_setup.figure), and
    its axes: those of this process's previous figure of the same layout, emptied (figure_setup.reused)."""
    def make():
        fig = figure(WIDTH, height, **margins)
        return fig, list(fig.subplots(rows, 1, sharex=sharex, squeeze=False)[:, 0])
    return figure_setup.reused((rows, height, sharex, tuple(sorted(margins.items()))), make)


def legend_above(ax, ncol=2):
    ax.legend(loc="lower center", bbox_to_anchor=(0.5, 1.0), ncol=ncol, frameon=False, borderaxespad=0.2,
              handlelength=1.8, columnspacing=1.0)




def fig2a_tracking(runs, out, suffix):
    fig, (ax,) = panels(1, 2.5, left=0.5, right=0.1, bottom=0.36, top=0.58)
    ref = max(runs, key=lambda r: len(r["log"]["t"]))["log"]  # the longest log carries the whole reference
    for r in runs:
        ax.plot(r["log"]["t"], 1e3 * r["log"]["x"], label=r["label"], **r["style"])
        mark_divergence(ax, r)
    ax.plot(ref["t"], 1e3 * ref["xd"], label="reference $x_d$", **REFERENCE)
    shared_ylim(ax, runs, "x", 1e3, extra=[1e3 * ref["xd"]])
    time_axis(ax, runs)
    ax.set_ylabel("x (mm)")
    legend_above(ax)
    save(fig, out / f"fig2a_tracking{suffix}")


def fig2b_control(runs, out, suffix):
    fig, (ax,) = panels(1, 2.5, left=0.55, right=0.1, bottom=0.36, top=0.58)
    for r in runs:
        ax.plot(r["log"]["t"], r["log"]["u"], label=r["label"], **r["style"])
        mark_divergence(ax, r)
    shared_ylim(ax, runs, "u")
    time_axis(ax, runs)
    ax.set_ylabel("u (V)")
    legend_above(ax)
    save(fig, out / f"fig2b_control{suffix}")


def fig3a_error(runs, out, suffix):
    """One panel per controller sharing t, each with its own y-scale: the errors differ by orders of magnitude.
    A diverged run's panel is scaled on its readable rows, with an inset of |e| over its whole duration."""
    height = 0.5 + 1.35 * len(runs)
    fig, axes = panels(len(runs), height, sharex=True, left=0.6, right=0.1, bottom=0.36, top=0.08, hspace=0.1)
    for ax, r in zip(axes, runs):
        e = 1e3 * r["log"]["e"]
        ax.plot(r["log"]["t"], e, label=r["label"], **r["style"])
        ax.axhline(0.0, color="0.7", lw=0.5, zorder=0)
        if diverged(r):
            mark_divergence(ax, r)
            set_ylim(ax, [e[readable(r)]])
            divergence_inset(ax, r, e, "|e| (mm)")
        ax.set_ylabel("e (mm)")
        ax.legend(loc="best")
    time_axis(axes[-1], runs)
    save(fig, out / f"fig3a_error{suffix}")


def band_visible(ax, two_sigma):
    """Whether a band of half-width two_sigma shows on ax: its median width at least VISIBLE of the y-range."""
    lo, hi = ax.get_ylim()
    return two_sigma.size > 0 and 2.0 * np.median(two_sigma) >= VISIBLE * (hi - lo)


def fig3b_disturbance(run, out, zoom_t0, suffix):
    """True d and d_hat over the run (top) and over a ZOOM_S window (middle, its interval shaded on top), with the
    2 sigma band where it can be seen; the estimation error d_hat - d against the band (bottom), where a band much
    narrower than d shows at all."""
    log = run["log"]
    t, d, d_hat, two_sigma = log["t"], log["d_true"], log["d_hat"], 2.0 * log["sigma_d"]
    t0 = min(zoom_t0, max(t[readable(run)][-1] - ZOOM_S, 0.0))  # a diverged run: the window ends before the blow-up
    fig, (top, middle, bottom) = panels(3, 5.0, left=0.62, right=0.17, bottom=0.36, top=0.42, hspace=0.32)
    band_label = r"$\hat d \pm 2\sigma_d$"
    hidden = []
    for ax, shown in ((top, np.ones_like(t, dtype=bool)), (middle, (t >= t0) & (t <= t0 + ZOOM_S))):
        ts, lo, hi = t[shown], (d_hat - two_sigma)[shown], (d_hat + two_sigma)[shown]
        ax.plot(ts, d[shown], color="k", lw=1.1, label="true $d$")
        ax.plot(ts, d_hat[shown], color="C3", lw=0.7, label=r"GP estimate $\hat d$")
        ax.set_xlim(ts[0], ts[-1])
        rows = readable(run)[shown]
        set_ylim(ax, [d[shown][rows], lo[rows], hi[rows]])
        if band_visible(ax, two_sigma[shown][rows]):
            ax.fill_between(ts, lo, hi, color="C3", alpha=0.25, lw=0, label=band_label)
        else:
            hidden.append(ax)
        ax.set_ylabel(r"d (m/s$^3$)")
    mark_divergence(top, run)
    top.axvspan(t0, t0 + ZOOM_S, color="0.88", zorder=0, label="window of the middle panel")
    top.text(0.01, 0.97, run["label"], transform=top.transAxes, va="top", fontsize=7,
             bbox=dict(facecolor="white", edgecolor="none", alpha=0.8, pad=1.0))
    middle.text(0.01, 0.97, f"t = {t0:g} to {t0 + ZOOM_S:g} s (shaded above)", transform=middle.transAxes,
                va="top", fontsize=7, bbox=dict(facecolor="white", edgecolor="none", alpha=0.8, pad=1.0))
    if hidden:  # say where the band went rather than list an invisible one
        middle.text(0.99, 0.03, r"$2\sigma_d$ band too narrow to see here: see below", transform=middle.transAxes,
                    ha="right", va="bottom", fontsize=6, color="C3")
    legend_above(top, ncol=2)
    bottom.fill_between(t, -two_sigma, two_sigma, color="C3", alpha=0.25, lw=0, label=r"$\pm 2\sigma_d$")
    bottom.plot(t, d_hat - d, color="C3", lw=0.7, label=r"$\hat d - d$")
    bottom.axhline(0.0, color="0.5", lw=0.5)
    bottom.set_xlim(0.0, t[-1])
    mark_divergence(bottom, run)
    set_ylim(bottom, [(d_hat - d)[readable(run)], two_sigma[readable(run)], -two_sigma[readable(run)]])
    bottom.set_ylabel(r"$\hat d - d$ (m/s$^3$)")
    bottom.legend(loc="lower right", ncol=2)
    if "two_sigma_coverage" in run["metrics"]:
        coverage = 100.0 * run["metrics"]["two_sigma_coverage"]
        bottom.text(0.01, 0.97, rf"$|\hat d - d| \leq 2\sigma_d$ in {coverage:.1f} % of the ticks",
                    transform=bottom.transAxes, va="top", fontsize=7,
                    bbox=dict(facecolor="white", edgecolor="none", alpha=0.8, pad=1.0))
    bottom.set_xlabel("t (s)")
    save(fig, out / f"fig3b_disturbance{suffix}")


def jobs(folder, fed, out, zoom, suffixes, say):
    """The figures of one compare folder into out, one (kind, weight, work) job per figure and suffix (.png, .pdf),
    kind naming both, its logs read here (or taken from fed: load); None when it holds no run. say(message) reports
    what is missing. The
    weights are the figures' PNG drawing times in units of fig2b's (CPU, the fastest of three rounds on the reproduce
    and compare folders, round four): fig3a 0.8 and 0.6 per panel or inset (a diverged run's), fig3b 3.2."""
    runs = load(folder, fed)
    if not runs:
        say(f"no {{{','.join(controller_kinds())}}}/log.csv in {folder}")
        return None
    out.mkdir(parents=True, exist_ok=True)
    # Fig. 3b is the learned compensator's: the first run whose sigma_d is positive somewhere (a GP).
    gp = [r for r in runs if np.nanmax(r["log"]["sigma_d"], initial=0.0) > 0.0]
    if not gp:
        say(f"no run with a GP (sigma_d > 0) in {folder}; fig3b_disturbance not drawn")
    found = []
    for suffix in suffixes:
        found += [(("fig2a", suffix), 1.2, functools.partial(fig2a_tracking, runs, out, suffix)),
                  (("fig2b", suffix), 1.0, functools.partial(fig2b_control, runs, out, suffix)),
                  (("fig3a", suffix), 0.8 + 0.6 * (len(runs) + sum(map(diverged, runs))),
                   functools.partial(fig3a_error, runs, out, suffix))]
        if gp:
            found.append((("fig3b", suffix), 3.2, functools.partial(fig3b_disturbance, gp[0], out, zoom, suffix)))
    return found


def by_kind(found):
    """The (kind, weight, work) jobs of every folder as one (weight, work) job per kind, its figures drawn in turn by
    one process: each after the first reuses the first's axes (panels), at about REUSED of its weight."""
    kinds = {}
    for kind, weight, work in found:
        kinds.setdefault(kind, []).append((weight, work))

    def in_turn(works):
        return lambda: max([work() or 0 for work in works])
    return [(group[0][0] + REUSED * sum(w for w, _ in group[1:]), in_turn([work for _, work in group]))
            for group in kinds.values()]


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("dirs", type=pathlib.Path, nargs="+", metavar="DIR", help="output folder of `ehagp compare`")
    p.add_argument("--out", type=pathlib.Path, help="folder for the figures (default: DIR; only with one DIR)")
    p.add_argument("--zoom", type=float, default=10.0, metavar="T0",
                   help=f"start of fig3b's {ZOOM_S:g} s window, s (default: 10)")
    p.add_argument("--pdf", action="store_true", help="also write each figure as .pdf")
    p.add_argument("--wait-fd", type=int, metavar="FD",
                   help="before reading the logs, wait for a byte on the inherited file descriptor FD (ehagp starts "
                        "this script while its runs compute and writes it when they are done); FD's end without one: "
                        "nothing drawn, exit status 0")
    p.add_argument("--columns-fd", type=int, metavar="FD",
                   help="with --wait-fd: the inherited file descriptor FD of a file into which ehagp writes the runs' "
                        "log values before it tells this script to draw (read instead of parsing their log.csv)")
    a = p.parse_args()
    if a.out and len(a.dirs) > 1:
        p.error("--out takes one DIR: each DIR's figures go into it")
    if a.columns_fd is not None and a.wait_fd is None:
        p.error("--columns-fd comes with --wait-fd: the file is complete only once ehagp writes the byte")
    if a.wait_fd is not None:
        try:
            controller_kinds()  # `ehagp schema --json`, and the first drawing's loads, while the runs compute
            figure_setup.warm()
            if not figure_setup.wait_for_go(a.wait_fd):
                return 0
        except OSError as e:
            p.error(f"--wait-fd {a.wait_fd}: {e.strerror}: give a file descriptor this process inherited, open to read")
    fed = {}
    if a.columns_fd is not None:
        try:
            fed = read_column_file(a.columns_fd)
        except OSError as e:
            p.error(f"--columns-fd {a.columns_fd}: {e.strerror}: give a file descriptor this process inherited, "
                    "open to read")

    def say(message):
        print(f"plot_figures: {message}", file=sys.stderr)

    # Every log read first, then the figures drawn by this process and forked copies of it (one per processor),
    # each kind of figure by one of them: the same bytes as one process drawing them all.
    status, work = 0, []
    for place, folder in enumerate(a.dirs):
        try:
            found = jobs(folder, {name: values for (at, name), values in fed.items() if at == place}, a.out or folder,
                         a.zoom, (".png", ".pdf") if a.pdf else (".png",), say)
        except RunError as e:
            say(str(e))
            found = None
        if found is None:
            status = 2
        else:
            work += found
    return max(status, figure_setup.draw_shared(by_kind(work)))


if __name__ == "__main__":
    figure_setup.run(main)
