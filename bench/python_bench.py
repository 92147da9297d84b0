#!/usr/bin/env python3
"""Benchmarks of the Python module (docs/benchmarks.md, "Python module"):

1. ehagp.run of the 90 s cobem2019-tuned scenario (SMC+GP) vs the C++
   run_scenario (bench_controller --benchmark_filter=ClosedLoopRun/smc_gp);
2. a Python loop of 9000 SmcController.step calls (per call, and what the
   Python side adds over the C++ step of BM_ControllerTick);
3. OnlineGp at N = 500 from Python (add + predict per pair, steady state) vs
   scikit-learn's refit on the same 500 pairs + predict;
4. a Dask sweep on a LocalCluster of 2 worker processes vs `ehagp sweep --jobs 2`
   (configs/sweeps/throughput.toml, 64 runs; or --dask-runs N: N runs of --dask-duration
   seconds of cobem2019-tuned SMC+GP, issue 25's row is 2000 runs of 10 s): runs/s and
   overhead per run, --rounds times alternately.

    PYTHONPATH=build/release/python /usr/bin/python3 bench/python_bench.py [--skip-dask]
    PYTHONPATH=build/release/python /usr/bin/python3 bench/python_bench.py --only-dask --dask-runs 2000 --rounds 3
"""

import argparse
import json
import os
import pathlib
import statistics
import subprocess
import tempfile
import time

import numpy as np

import ehagp

ROOT = pathlib.Path(__file__).resolve().parents[1]
BIN = ROOT / "build" / "release" / "bin"


def median_time(f, repeat):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        f()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def cpp_benchmark(name, flt):
    p = subprocess.run([str(BIN / name), f"--benchmark_filter={flt}", "--benchmark_format=json",
                        "--benchmark_repetitions=5", "--benchmark_report_aggregates_only=true"],
                       capture_output=True, text=True, check=True)
    for b in json.loads(p.stdout)["benchmarks"]:
        if b.get("aggregate_name") == "median":
            return b
    raise RuntimeError(f"no median in {name} {flt}")


def bench_run():
    s = ehagp.scenario("cobem2019-tuned")
    ehagp.run(s)
    py = median_time(lambda: ehagp.run(s, "smc-gp"), 21)
    cpp = cpp_benchmark("bench_controller", "ClosedLoopRun/smc_gp$")
    cpp_s = cpp["real_time"] / 1e3  # ms
    print(f"ehagp.run, 90 s cobem2019-tuned smc-gp: {1e3 * py:.2f} ms (median of 21); "
          f"C++ run_scenario {1e3 * cpp_s:.2f} ms (median of 5): ratio {py / cpp_s:.2f}")


def bench_step():
    s = ehagp.scenario("cobem2019-tuned")
    r = ehagp.run(s, "smc-gp")
    t, y = r.t.tolist(), r.x.tolist()
    ticks = list(zip(t, y))
    assert len(ticks) >= 9000
    ticks = ticks[:9000]

    def loop():
        c = ehagp.SmcController(s, "smc-gp")
        step = c.step
        for tk, yk in ticks:
            step(tk, yk)

    def empty():
        for tk, yk in ticks:
            pass
    per_call = median_time(loop, 15) / 9000
    base = median_time(empty, 15) / 9000
    cpp = cpp_benchmark("bench_controller", "ControllerTick/smc_gp_N10$")
    cpp_ns = cpp["median_ns"]
    print(f"SmcController.step from Python, 9000 calls: {1e9 * per_call:.0f} ns per call "
          f"(empty loop {1e9 * base:.0f} ns; C++ step median {cpp_ns:.0f} ns; "
          f"Python overhead {1e9 * (per_call - base) - cpp_ns:.0f} ns)")


def bench_gp():
    from sklearn.gaussian_process import GaussianProcessRegressor
    from sklearn.gaussian_process.kernels import RBF, ConstantKernel
    n = 500
    rng = np.random.default_rng(3)
    X = rng.uniform(-5, 5, size=(3 * n, 1))
    y = np.sin(X[:, 0]) + 0.1 * rng.standard_normal(3 * n)
    gp = ehagp.OnlineGp(1, n, (0.1, 1.0, 1.0))
    for k in range(n):
        gp.add(X[k], y[k])
    q = np.array([[0.3]])
    t0 = time.perf_counter()
    for k in range(n, 3 * n):
        gp.add(X[k], y[k])
        gp.predict(q)
    ours = (time.perf_counter() - t0) / (2 * n)
    kernel = ConstantKernel(1.0, "fixed") * RBF(1.0, "fixed")

    def refit():
        sk = GaussianProcessRegressor(kernel=kernel, alpha=0.01, optimizer=None).fit(X[-n:], y[-n:])
        sk.predict(q, return_std=True)
    sk = median_time(refit, 21)
    print(f"OnlineGp N = {n}, add + predict per pair: {1e6 * ours:.0f} us; "
          f"scikit-learn refit + predict: {1e3 * sk:.2f} ms ({sk / ours:.0f}x)")


SPEC = """[sweep]
name = "dask-bench"
description = "{runs} runs of {duration} s of cobem2019-tuned, SMC+GP, for runs/s"
base = "cobem2019-tuned"
controllers = ["smc-gp"]
seed = 1
samples = {runs}

[set]
sensor.noise_std_m = 1e-6
simulation.duration_s = {duration}

[random]
sensor.seed = {{ dist = "integer", low = 1, high = 1000000000 }}
"""


def bench_dask(runs, duration, rounds):
    import distributed
    with tempfile.TemporaryDirectory() as d:
        if runs:
            spec = pathlib.Path(d) / "spec.toml"
            spec.write_text(SPEC.format(runs=runs, duration=duration))
        else:
            spec = ROOT / "configs" / "sweeps" / "throughput.toml"
        with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                                      dashboard_address=None) as cluster, distributed.Client(cluster) as client:
            client.run(lambda: __import__("ehagp"))  # import on the workers before timing
            for k in range(rounds):  # alternately, so both see the same load
                t0 = time.perf_counter()
                subprocess.run([str(BIN / "ehagp"), "sweep", str(spec), "--jobs", "2", "--quiet", "--out",
                                f"{d}/cli{k}"], check=True, capture_output=True)
                cli = time.perf_counter() - t0
                t0 = time.perf_counter()
                r = ehagp.sweep(spec, client=client, out=f"{d}/dask{k}")
                dask = time.perf_counter() - t0
                n = r.ran
                print(f"round {k + 1}: sweep of {n} runs ({spec.name}): ehagp sweep --jobs 2 {cli:.2f} s "
                      f"({n / cli:.1f} runs/s); Dask 2 workers {dask:.2f} s ({n / dask:.1f} runs/s, "
                      f"{cli / dask:.2f}x the CLI): overhead {1e3 * (dask - cli) / n:.2f} ms per run", flush=True)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--skip-dask", action="store_true")
    p.add_argument("--only-dask", action="store_true")
    p.add_argument("--dask-runs", type=int, default=0, help="runs of the Dask sweep (default: throughput.toml's 64)")
    p.add_argument("--dask-duration", type=float, default=10.0, help="seconds of each with --dask-runs")
    p.add_argument("--rounds", type=int, default=1, help="rounds of the Dask comparison")
    a = p.parse_args()
    print(f"load average before: {os.getloadavg()[0]:.2f} (1 min) on {os.cpu_count()} cores")
    if not a.only_dask:
        bench_run()
        bench_step()
        bench_gp()
    if not a.skip_dask:
        bench_dask(a.dask_runs, a.dask_duration, a.rounds)
    print(f"load average after: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
