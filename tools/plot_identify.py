"""Measured vs simulated position of an identification (ehagp identify).

usage: plot_identify.py FIT.csv OUT.png T_VALIDATION
FIT.csv has the columns t,u,y,y_sim; T_VALIDATION (s) is where the validation part starts.
"""
import sys

import figure_setup  # noqa: I100  (first: exits 3 without matplotlib, ehagp: "skipped")
from figure_setup import figure, save
import numpy as np


def main(argv):
    if len(argv) != 4:
        print(__doc__, file=sys.stderr)
        return 2
    data = np.genfromtxt(argv[1], delimiter=",", names=True)
    t_val = float(argv[3])
    fig = figure(9.0, 7.0, left=0.8, right=0.2, bottom=0.5, top=0.35, hspace=0.12)
    ax_y, ax_e, ax_u = fig.subplots(3, 1, sharex=True)
    ax_y.plot(data["t"], 1e3 * data["y"], lw=0.8, label="measured y")
    ax_y.plot(data["t"], 1e3 * data["y_sim"], lw=0.8, ls="--", label="simulated (identified plant)")
    ax_y.set_ylabel("position (mm)")
    ax_y.legend(loc="upper right")
    ax_e.plot(data["t"], 1e6 * (data["y"] - data["y_sim"]), lw=0.6, color="C3")
    ax_e.set_ylabel("y - y_sim (um)")
    ax_u.plot(data["t"], data["u"], lw=0.4, color="C2")
    ax_u.set_ylabel("u (V)")
    ax_u.set_xlabel("t (s)")
    for ax in (ax_y, ax_e, ax_u):
        ax.axvline(t_val, color="k", lw=0.8, ls=":")
        ax.grid(alpha=0.3)
    ax_y.set_title("estimation | validation (dotted line)")
    save(fig, argv[2], dpi=110)
    return 0


if __name__ == "__main__":
    figure_setup.run(main, sys.argv)
