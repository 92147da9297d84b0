"""Measured vs simulated position of an identification (ehagp identify).

usage: plot_identify.py FIT.csv OUT.png T_VALIDATION
FIT.csv has the columns t,u,y,y_sim; T_VALIDATION (s) is where the validation part starts.
"""
import sys

import numpy as np

from figure_setup import plt, save  # exits 3 without matplotlib (ehagp: "skipped")


def main(argv):
    if len(argv) != 4:
        print(__doc__, file=sys.stderr)
        return 2
    data = np.genfromtxt(argv[1], delimiter=",", names=True)
    t_val = float(argv[3])
    fig, (ax_y, ax_e, ax_u) = plt.subplots(3, 1, sharex=True, figsize=(9, 7))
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
    fig.tight_layout()
    save(fig, argv[2], dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
