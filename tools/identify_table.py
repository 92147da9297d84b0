"""The per-plant identification errors of docs/identify.md (issue 13).

usage: /usr/bin/python3 tools/identify_table.py EHAGP WORKDIR

For the paper's plant and three plants with beta_e, M, Ps, the valve gains and
the dead-zone edges changed by up to +-30%: ehagp excite -> ehagp simulate
(2 um quantization + 1 um noise, the weak position hold) -> ehagp identify
(M and Ps known), then the errors against `ehagp params` of the true plant.
Every program runs with an argument list (no shell).
"""
import json
import os
import subprocess
import sys
import tomllib

PLANTS = {
    "paper": {},
    "A": {"bulk_modulus_Pa": 1.3, "load_mass_kg": 0.8, "supply_pressure_Pa": 0.75, "valve_gain_left_m_V": 1.2,
          "valve_gain_right_m_V": 0.85, "deadzone_left_V": 1.3, "deadzone_right_V": 1.2},
    "B": {"bulk_modulus_Pa": 0.7, "load_mass_kg": 1.3, "supply_pressure_Pa": 1.15, "valve_gain_left_m_V": 0.75,
          "valve_gain_right_m_V": 1.3, "deadzone_left_V": 0.7, "deadzone_right_V": 1.3},
    "C": {"bulk_modulus_Pa": 1.15, "load_mass_kg": 1.15, "supply_pressure_Pa": 1.3, "valve_gain_left_m_V": 1.3,
          "valve_gain_right_m_V": 0.7, "deadzone_left_V": 1.2, "deadzone_right_V": 0.75},
}
SIM = ["--set", "simulation.sim_rate_hz=2000", "--set", "sensor.quantization_m=2e-6",
       "--set", "sensor.noise_std_m=1e-6"]
HOLD = ["--hold-gain", "60"]
SYMBOL = {"bulk_modulus_Pa": "βe", "load_mass_kg": "M", "supply_pressure_Pa": "Ps", "valve_gain_left_m_V": "kl",
          "valve_gain_right_m_V": "kr", "deadzone_left_V": "δl", "deadzone_right_V": "δr"}


def run(argv):
    return subprocess.run(argv, check=True, capture_output=True, text=True).stdout


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    ehagp, work = argv[1], argv[2]
    os.makedirs(work, exist_ok=True)
    u_csv = os.path.join(work, "U.csv")
    run([ehagp, "excite", "--out", u_csv, "--duration", "60", "--rate", "1000", "--seed", "1"])
    defaults = tomllib.loads(run([ehagp, "config", "--dump"]))["plant"]
    print("| plant | changes | known | b_left err | b_right err | omega_h err | delta_l err (V) | delta_r err (V) "
          "| validation NRMSE | VAF (%) |")
    print("|---|---|---|---:|---:|---:|---:|---:|---:|---:|")
    for name, factors in PLANTS.items():
        sets = []
        for key, f in factors.items():
            sets += ["--set", f"plant.{key}={defaults[key] * f!r}"]
        truth = json.loads(run([ehagp, "params", "--json"] + sets))
        x_csv = os.path.join(work, f"X_{name}.csv")
        run([ehagp, "simulate", "--input", u_csv, "--out", x_csv] + SIM + sets + HOLD)
        mass = defaults["load_mass_kg"] * factors.get("load_mass_kg", 1.0)
        ps = defaults["supply_pressure_Pa"] * factors.get("supply_pressure_Pa", 1.0)
        dl = defaults["deadzone_left_V"] * factors.get("deadzone_left_V", 1.0)
        dr = defaults["deadzone_right_V"] * factors.get("deadzone_right_V", 1.0)
        changes = ", ".join(f"{SYMBOL[k]} ×{v}" for k, v in factors.items()) or "none"
        for known in ([f"M={mass!r},P_s={ps!r}"], []):
            out = os.path.join(work, f"plant_{name}{'_known' if known else ''}.toml")
            run([ehagp, "identify", x_csv, "--out", out] + (["--known"] + known if known else []))
            with open(out, "rb") as f:
                ident = tomllib.load(f)["identified"]
            rel = lambda a, b: f"{100.0 * (a - b) / b:+.3f}%"  # noqa: E731
            print(f"| {name} | {changes} | {'M, Ps' if known else 'none'} "
                  f"| {rel(ident['b_left'], truth['b_at_rest_left'])} "
                  f"| {rel(ident['b_right'], truth['b_at_rest_right'])} "
                  f"| {rel(ident['omega_h_hz'], truth['omega_h_hz'])} "
                  f"| {ident['deadzone_left_V'] - dl:+.4f} | {ident['deadzone_right_V'] - dr:+.4f} "
                  f"| {ident['nrmse']:.4f} | {ident['vaf_percent']:.3f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
