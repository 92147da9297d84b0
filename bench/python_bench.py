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
   seconds of cobem2019-tuned SMC+GP, issue 25's row is 2000 runs of 10 s): runs/s,
   overhead per run and CPU of each side, with Dask's default settings and under
   ehagp.dask_throughput_settings(), --rounds times alternately (a fresh cluster each).

    PYTHONPATH=build/release/python /usr/bin/python3 bench/python_bench.py [--skip-dask]
    PYTHONPATH=build/release/python /usr/bin/python3 bench/python_bench.py --only-dask --dask-runs 2000 --rounds 3
"""

import argparse
import json
import os
import pathlib
import resource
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


def cli_sweep(spec, out):
    """`ehagp sweep --jobs 2` of the spec: its wall and CPU seconds."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    subprocess.run([str(BIN / "ehagp"), "sweep", str(spec), "--jobs", "2", "--quiet", "--out", str(out)], check=True,
                   capture_output=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return time.perf_counter() - t0, after.ru_utime + after.ru_stime - before.ru_utime - before.ru_stime


def process_seconds():
    return sum(os.times()[:2])


def dask_sweep(spec, out, settings):
    """ehagp.sweep on a LocalCluster(2 processes x 1 thread) started (untimed) under those Dask settings: its wall
    seconds and the CPU seconds of the driver (client, scheduler and nannies) and of the two workers."""
    import dask
    import distributed
    with dask.config.set(settings), distributed.LocalCluster(
            n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        client.run(lambda: __import__("ehagp"))  # import on the workers before timing
        driver, workers = process_seconds(), client.run(process_seconds)
        t0 = time.perf_counter()
        r = ehagp.sweep(spec, client=client, out=out)
        wall = time.perf_counter() - t0
        driver, workers = process_seconds() - driver, sum(client.run(process_seconds).values()) - sum(workers.values())
    return r.ran, wall, driver, workers


def bench_dask(runs, duration, rounds):
    """Each round: `ehagp sweep --jobs 2`, then ehagp.sweep on a fresh LocalCluster(2) with Dask's defaults; the CLI
    again, then a fresh cluster under ehagp.dask_throughput_settings(); the two alternate their order by round."""
    variants = [("defaults", {}), ("throughput settings", ehagp.dask_throughput_settings())]
    ratios = {name: [] for name, _ in variants}
    with tempfile.TemporaryDirectory() as d:
        if runs:
            spec = pathlib.Path(d) / "spec.toml"
            spec.write_text(SPEC.format(runs=runs, duration=duration))
        else:
            spec = ROOT / "configs" / "sweeps" / "throughput.toml"
        for k in range(rounds):
            for name, settings in variants if k % 2 == 0 else variants[::-1]:
                cli, cli_cpu = cli_sweep(spec, f"{d}/cli{k}{name}")
                n, wall, driver, workers = dask_sweep(spec, f"{d}/dask{k}{name}", settings)
                ratios[name].append(cli / wall)
                print(f"round {k + 1}, load {os.getloadavg()[0]:.2f}: {n} runs ({spec.name}): ehagp sweep --jobs 2 "
                      f"{cli:.2f} s ({n / cli:.0f} runs/s, CPU {cli_cpu:.2f} s); Dask 2 workers, {name}: {wall:.2f} s "
                      f"({n / wall:.0f} runs/s, CPU driver {driver:.2f} + workers {workers:.2f} s): {cli / wall:.2f}x "
                      f"the CLI, overhead {1e3 * (wall - cli) / n:.2f} ms per run", flush=True)
    for name, r in ratios.items():
        print(f"Dask, {name}: median {statistics.median(r):.2f}x the CLI's runs/s over {len(r)} rounds")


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
