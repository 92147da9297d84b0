#!/usr/bin/env python3
"""The sliding-window GP of the controller as a library, against scikit-learn.

A noisy sine arrives one sample at a time; ehagp.OnlineGp keeps the last N
pairs and updates its Cholesky factor in O(N^2) per pair, while scikit-learn
refits its GaussianProcessRegressor on the same window (O(N^3)). Both predict
the same mean and std (to ~1e-9); the timings show the difference.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/gp_on_its_own.py --window 100 --steps 300
"""

import argparse
import time

import numpy as np
from sklearn.gaussian_process import GaussianProcessRegressor
from sklearn.gaussian_process.kernels import RBF, ConstantKernel

import ehagp


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--window", type=int, default=100, help="N, pairs kept")
    p.add_argument("--steps", type=int, default=300, help="pairs streamed in")
    p.add_argument("--queries", type=int, default=50, help="test points predicted after each pair")
    a = p.parse_args()

    noise, signal, lengthscale = 0.1, 1.0, 0.5
    rng = np.random.default_rng(1)
    x = np.linspace(0.0, 6.0 * np.pi, a.steps)
    y = np.sin(x) + noise * rng.standard_normal(a.steps)

    gp = ehagp.OnlineGp(1, a.window, {"noise_std": noise, "signal_std": signal, "lengthscales": [lengthscale]})
    kernel = ConstantKernel(signal ** 2, "fixed") * RBF(lengthscale, "fixed")
    t_ours = t_sk = 0.0
    worst_mean = worst_std = 0.0
    for k in range(a.steps):
        lo = max(0, k + 1 - a.window)
        q = np.linspace(x[lo], x[k] + 0.5, a.queries).reshape(-1, 1)
        t0 = time.perf_counter()
        gp.add([x[k]], y[k])
        mean, std = gp.predict(q)
        t1 = time.perf_counter()
        sk = GaussianProcessRegressor(kernel=kernel, alpha=noise ** 2, optimizer=None)
        sk.fit(x[lo:k + 1].reshape(-1, 1), y[lo:k + 1])
        sk_mean, sk_std = sk.predict(q, return_std=True)
        t2 = time.perf_counter()
        t_ours += t1 - t0
        t_sk += t2 - t1
        worst_mean = max(worst_mean, float(np.max(np.abs(mean - sk_mean))))
        worst_std = max(worst_std, float(np.max(np.abs(std - sk_std))))

    print(f"window N = {a.window}, {a.steps} pairs, {a.queries} predictions after each")
    print(f"max |mean - sklearn| = {worst_mean:.2e}, max |std - sklearn| = {worst_std:.2e}")
    print(f"ehagp.OnlineGp add + predict: {1e6 * t_ours / a.steps:9.1f} us per pair")
    print(f"scikit-learn refit + predict: {1e6 * t_sk / a.steps:9.1f} us per pair ({t_sk / t_ours:.0f}x)")
    if not (worst_mean < 1e-8 and worst_std < 1e-8):
        raise SystemExit("the two GPs disagree")


if __name__ == "__main__":
    main()
