"""What the figure scripts ehagp runs (plot_figures.py, plot_runs.py, plot_tune.py, plot_identify.py) share:
matplotlib with the Agg backend, the paper's style, y-limits that ignore a blow-up, and the atomic save.

Importing it without matplotlib prints how to install it and exits with status 3 (NO_MATPLOTLIB), which ehagp
reports as "figures skipped", so ehagp starts no separate probe.
"""
import os
import sys

NO_MATPLOTLIB = 3  # apps/ehagp/figure_script.hpp, kFigureScriptNoMatplotlib
try:
    import matplotlib
except ImportError:
    print(f"{os.path.basename(sys.argv[0])}: matplotlib is missing: apt-get install python3-matplotlib",
          file=sys.stderr)
    sys.exit(NO_MATPLOTLIB)
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

DPI = 200

plt.rcParams.update({"font.size": 8, "axes.labelsize": 8, "legend.fontsize": 7, "xtick.labelsize": 7,
                     "ytick.labelsize": 7, "lines.linewidth": 1.0, "axes.linewidth": 0.6, "legend.framealpha": 0.85,
                     "axes.formatter.limits": (-3, 4), "pdf.fonttype": 3})


def set_ylim(ax, arrays, pad=0.06):
    """y-limits spanning the finite values of the given arrays, padded; nothing if there are none."""
    values = np.concatenate([a[np.isfinite(a)] for a in arrays]) if arrays else np.empty(0)
    if not values.size:
        return
    lo, hi = values.min(), values.max()
    span = hi - lo if hi > lo else max(abs(hi), 1e-12)
    ax.set_ylim(lo - pad * span, hi + pad * span)


def save(fig, *paths, dpi=DPI):
    """Writes the figure to each path (the format from its suffix) as PATH.partial, then renames it: a killed run
    never leaves a half-written figure. Closes the figure."""
    for path in paths:
        partial = f"{path}.partial"
        fig.savefig(partial, dpi=dpi, format=str(path).rsplit(".", 1)[-1])
        os.replace(partial, path)
    plt.close(fig)
