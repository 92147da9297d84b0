#!/usr/bin/env python3
"""The paper's Fig. 3 from Python: (a) the tracking error of SMC and SMC+GP,
(b) the true disturbance d, the GP estimate d_hat and its 2 sigma band.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/reproduce_fig3.py --out out/py-fig3

Writes OUT/fig3a_error.png and OUT/fig3b_disturbance.png and prints the RMS errors.
"""

import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import ehagp  # noqa: E402

LABELS = {"smc": "SMC", "smc-gp": "SMC+GP"}


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scenario", default="cobem2019-tuned", help="built-in scenario or TOML file")
    p.add_argument("--out", default="out/py-fig3", help="folder for the two PNG files")
    p.add_argument("--zoom", type=float, default=10.0, help="start of fig. 3b's 2 s window, s")
    a = p.parse_args()
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)

    runs = ehagp.compare(a.scenario, controllers=("smc", "smc-gp"))
    for name, r in runs.items():
        print(f"{LABELS[name]:7s} RMS e = {1e3 * r.metrics['rms_error_m']:.3g} mm"
              f"{'  (diverged)' if r.metrics['diverged'] else ''}")

    fig, axes = plt.subplots(2, 1, figsize=(7, 5), sharex=True)
    for ax, (name, r) in zip(axes, runs.items()):
        ax.plot(r.t, 1e3 * r.e, lw=0.8, color="C0" if name == "smc" else "C3")
        ax.set_ylabel("e (mm)")
        ax.set_title(f"{LABELS[name]}: RMS {1e3 * r.metrics['rms_error_m']:.3g} mm", fontsize=9)
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("t (s)")
    fig.suptitle("Fig. 3a: tracking error e = x - x_d")
    fig.tight_layout()
    fig.savefig(out / "fig3a_error.png", dpi=120)
    plt.close(fig)

    gp = runs["smc-gp"]
    shown = (gp.t >= a.zoom) & (gp.t <= a.zoom + 2.0)
    fig, ax = plt.subplots(figsize=(7, 3.5))
    t, d_hat, band = gp.t[shown], gp.d_hat[shown], 2.0 * gp.sigma_d[shown]
    ax.fill_between(t, d_hat - band, d_hat + band, color="C3", alpha=0.25, lw=0, label=r"$\hat d \pm 2\sigma_d$")
    ax.plot(t, gp.d_true[shown], color="k", lw=1.1, label="true $d$")
    ax.plot(t, d_hat, color="C3", lw=0.7, label=r"GP estimate $\hat d$")
    ax.set_xlabel("t (s)")
    ax.set_ylabel(r"d (m/s$^3$)")
    ax.set_title(f"Fig. 3b: disturbance, SMC+GP, {a.zoom:g}-{a.zoom + 2:g} s; "
                 f"2 sigma coverage {gp.metrics['two_sigma_coverage']:.2f}", fontsize=9)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out / "fig3b_disturbance.png", dpi=120)
    plt.close(fig)
    assert np.isfinite(gp.d_hat).all()
    print(f"wrote {out / 'fig3a_error.png'} and {out / 'fig3b_disturbance.png'}")


if __name__ == "__main__":
    main()
