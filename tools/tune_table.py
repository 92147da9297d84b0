"""Issue 13 item 5: ehagp tune from the literal cobem2019 with only an identified plant.toml.

usage: /usr/bin/python3 tools/tune_table.py EHAGP WORKDIR [--rate HZ] [--plants paper,A,B,C]
                                            [--draws N] [--candidates K] [--verify-draws N] [--jobs J]

For each plant (the paper's, and A, B, C of tools/identify_table.py: beta_e, M, Ps,
valve gains and dead-zone edges changed by up to +-30 %), as a rig engineer would:
  ehagp excite -> ehagp simulate (the stand-in rig: the TRUE plant, 2 um quantization +
  1 um noise, the weak position hold) -> ehagp identify (nothing known) -> ehagp tune
  --plant plant.toml (it sees only that file) -> verify on the TRUE plant: ehagp run of the
  tuned scenario with smc-gp and smc, a grid of plain SMC gains (kappa x phi) for the best
  plain SMC, and a Monte Carlo sweep of --verify-draws plants within +-20 % around the
  true plant (ehagp sweep, base_config = the tuned scenario). Prints one Markdown row per
  plant. Every program runs with an argument list (no shell).
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import time
import tomllib

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from identify_table import HOLD, PLANTS, SIM  # noqa: E402  (the same plants and rig as docs/identify.md)

SENSOR = ["--sensor-quantization", "2e-6", "--sensor-noise", "1e-6"]
MISMATCH = ["bulk_modulus_Pa", "load_mass_kg", "supply_pressure_Pa", "valve_gain_left_m_V", "valve_gain_right_m_V",
            "deadzone_left_V", "deadzone_right_V"]
KAPPAS = [1e3, 3e3, 1e4, 3e4, 1e5]
PHIS = [0.2, 0.8, 3.0]


def run(argv):
    return subprocess.run(argv, check=True, capture_output=True, text=True)


def toml_value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, str):
        return json.dumps(v)  # a TOML basic string
    if isinstance(v, list):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    return repr(v)


def on_true_plant(tuned, true_plant, path):
    """The tuned scenario with the TRUE plant as [plant] (the rig), written to path."""
    with open(tuned, "rb") as f:
        doc = tomllib.load(f)
    doc["plant"] = true_plant
    with open(path, "w") as f:
        for section, table in doc.items():
            f.write(f"[{section}]\n" + "".join(f"{k} = {toml_value(v)}\n" for k, v in table.items()) + "\n")


def metrics(ehagp, config, sets, controller, out):
    r = subprocess.run([ehagp, "run", "--config", config, "--controller", controller, "--out", out] + sets,
                       capture_output=True, text=True)
    if r.returncode not in (0, 3):  # 3: diverged, metrics.json written
        raise RuntimeError(f"ehagp run exited with {r.returncode}: {r.stderr}")
    with open(os.path.join(out, "metrics.json")) as f:
        return json.load(f)


def sweep(ehagp, spec_text, path, out, sets, jobs):
    shutil.rmtree(out, ignore_errors=True)  # this script's own folder: a new plan each time
    with open(path, "w") as f:
        f.write(spec_text)
    run([ehagp, "sweep", path, "--out", out, "--jobs", str(jobs)] + sets)
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f)


def stat(group, metric, key):
    return group["metrics"][metric][key]


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("ehagp")
    ap.add_argument("work")
    ap.add_argument("--rate", type=float, default=100.0)
    ap.add_argument("--plants", default="paper,A,B,C")
    ap.add_argument("--draws", type=int, default=24)
    ap.add_argument("--candidates", type=int, default=40)
    ap.add_argument("--verify-draws", type=int, default=200)
    ap.add_argument("--jobs", type=int, default=0)
    a = ap.parse_args(argv[1:])
    ehagp, work = os.path.abspath(a.ehagp), os.path.abspath(a.work)
    os.makedirs(work, exist_ok=True)
    u_csv = os.path.join(work, "U.csv")
    run([ehagp, "excite", "--out", u_csv, "--duration", "60", "--rate", "1000", "--seed", "1"])
    defaults = tomllib.loads(run([ehagp, "config", "--dump"]).stdout)["plant"]
    print(f"tune at {a.rate:g} Hz, sensor 2 um + 1 um, --draws {a.draws} --candidates {a.candidates}; "
          f"verified on the true plant, mismatch sweep of {a.verify_draws} draws within +-20 % around it")
    print("| plant | first guess SMC+GP | tuned SMC+GP | TV u (V) | tuned plain SMC | best plain SMC (κ, φ; TV u) "
          "| SMC+GP / plain | mismatch SMC+GP mean / p95 | diverged | tune wall time |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    jobs = a.jobs if a.jobs > 0 else os.cpu_count()
    for name in a.plants.split(","):
        factors = PLANTS[name]
        d = os.path.join(work, name)
        os.makedirs(d, exist_ok=True)
        sets = []
        for key, f in factors.items():
            sets += ["--set", f"plant.{key}={defaults[key] * f!r}"]
        x_csv = os.path.join(d, "X.csv")
        run([ehagp, "simulate", "--input", u_csv, "--out", x_csv] + SIM + sets + HOLD)
        plant = os.path.join(d, "plant.toml")
        run([ehagp, "identify", x_csv, "--out", plant])
        tuned = os.path.join(d, "tuned.toml")
        start = time.monotonic()
        run([ehagp, "tune", "--plant", plant, "--rate", f"{a.rate:g}"] + SENSOR +
            ["--draws", str(a.draws), "--candidates", str(a.candidates), "--jobs", str(jobs), "--out", tuned])
        wall = time.monotonic() - start
        # The true plant: the scenario's [plant] is the identified one; the rig's is this.
        true_plant = {k: defaults[k] * factors.get(k, 1.0) for k in defaults}
        on_true_plant(tuned, true_plant, os.path.join(d, "verify.toml"))
        true_sets = []
        verify = os.path.join(d, "verify.toml")
        gp = metrics(ehagp, verify, true_sets, "smc-gp", os.path.join(d, "run_gp"))
        smc = metrics(ehagp, verify, true_sets, "smc", os.path.join(d, "run_smc"))
        first_cfg = os.path.join(d, "first.toml")  # the first guess: tune with one candidate
        run([ehagp, "tune", "--plant", plant, "--rate", f"{a.rate:g}"] + SENSOR +
            ["--draws", "1", "--candidates", "1", "--jobs", str(jobs), "--out", first_cfg])
        on_true_plant(first_cfg, true_plant, os.path.join(d, "verify_first.toml"))
        first = metrics(ehagp, os.path.join(d, "verify_first.toml"), true_sets, "smc-gp", os.path.join(d, "run_first"))
        rel = "verify.toml"
        grid = sweep(ehagp, f'[sweep]\nbase_config = "{rel}"\ncontrollers = ["smc"]\n\n[grid]\n'
                            f'"controller.kappa" = {KAPPAS}\n"controller.phi" = {PHIS}\n',
                     os.path.join(d, "plain_grid.toml"), os.path.join(d, "plain_grid"), true_sets, jobs)
        best = None
        for g in grid["by_grid_point"]:
            if g["ok"] == 0:
                continue
            rms = stat(g, "rms_error_m", "mean")
            if best is None or rms < best[0]:
                best = (rms, dict(g["grid"]), stat(g, "total_variation_u_V", "mean"))
        random = "\n".join(f'{k} = {{ dist = "uniform", low = 0.8, high = 1.2, relative = true }}' for k in MISMATCH)
        mc = sweep(ehagp, f'[sweep]\nbase_config = "{rel}"\ncontrollers = ["smc-gp"]\nseed = 2019\n'
                          f'samples = {a.verify_draws}\n\n[random.plant]\n{random}\n',
                   os.path.join(d, "mismatch.toml"), os.path.join(d, "mismatch"), true_sets, jobs)
        g = mc["by_controller"][0]
        um = lambda m: f"{1e6 * m:.1f} µm" if m < 1e-3 else f"{1e3 * m:.2f} mm"  # noqa: E731
        best_text = (f"{um(best[0])} ({best[1]['controller.kappa']}, {best[1]['controller.phi']}; {best[2]:.0f} V)"
                     if best else "all diverged")
        ratio = smc["rms_error_m"] / gp["rms_error_m"] if not gp["diverged"] else float("nan")
        print(f"| {name} | {um(first['rms_error_m'])} | {um(gp['rms_error_m'])} | {gp['total_variation_u_V']:.0f} "
              f"| {um(smc['rms_error_m'])}{' (diverged)' if smc['diverged'] else ''} | {best_text} | {ratio:.0f}x "
              f"| {um(stat(g, 'rms_error_m', 'mean'))} / {um(stat(g, 'rms_error_m', 'p95'))} "
              f"| {g['diverged'] + g['failed']} of {g['runs']} | {wall:.0f} s |", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
