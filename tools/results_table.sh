#!/usr/bin/env bash
# Issue 7's comparison: plain SMC, the paper's GP on s, GPs on learned features
# (hyperparameters fitted by `ehagp fit-gp`), the held-input prior mean, the
# nominal model, and the oracle, on cobem2019-tuned, -noise and -mismatch.
# Writes docs/results.md (or $2). Usage: tools/results_table.sh [path/to/ehagp] [out.md]
set -euo pipefail
cd "$(dirname "$0")/.."
ehagp=${1:-build/release/bin/ehagp}
out_md=${2:-docs/results.md}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# 1. Fit the hyperparameters on a logged run of cobem2019-tuned (the GP's own
#    training pairs), once per feature set and prior mean.
"$ehagp" run --scenario cobem2019-tuned --controller smc-gp --out "$work/log-zero" > /dev/null
"$ehagp" run --scenario cobem2019-tuned --controller smc-gp --set gp.prior_mean=held-input \
  --out "$work/log-held" > /dev/null
fit() {  # fit NAME LOG PRIOR FEATURES
  "$ehagp" fit-gp "$work/$2/log.csv" --features "$4" --prior-mean "$3" --b-hat 380 --max-points 500 \
    --out "$work/$1.toml" > "$work/$1.fit.txt" 2>&1
  sed -i '/ searches done, /d' "$work/$1.fit.txt"  # fit-gp's progress lines depend on the machine's speed
}
fit feat-zero log-zero zero xdot,xddot
fit feat-held log-held held-input xdot,xddot
fit s-held log-held held-input s

# 2. Run every variant on every scenario.
variants=(
  "smc|plain SMC (best constant kappa)|--controller smc"
  "gp-s|paper: GP on s, zero prior, sigma_f = 3, gamma = 50|--controller smc-gp"
  "gp-feat|GP on (xdot, xddot), zero prior, fitted|--controller smc-gp --config @feat-zero"
  "gp-nominal|GP on s with the nominal model f_hat = -a^T x_hat|--controller smc-gp --set controller.nominal_model=true"
  "gp-s-held|GP on s, held-input prior, paper hyperparameters|--controller smc-gp --set gp.prior_mean=held-input"
  "gp-s-held-fit|GP on s, held-input prior, fitted|--controller smc-gp --config @s-held"
  "gp-feat-held|GP on (xdot, xddot), held-input prior, fitted|--controller smc-gp --config @feat-held"
  "oracle|oracle: true d at the current state, held input|--controller smc-oracle"
)
# A fitted snippet holds only [gp]: "@NAME" layers it over the scenario at hand.
for scenario in cobem2019-tuned cobem2019-noise cobem2019-mismatch; do
  for v in "${variants[@]}"; do
    IFS='|' read -r id _ args <<< "$v"
    if [[ $args == *@* ]]; then
      snippet=${args##*@}
      printf '[scenario]\nbase = "%s"\nname = "%s"\n\n' "$scenario" "$scenario" > "$work/$scenario-$snippet.toml"
      cat "$work/$snippet.toml" >> "$work/$scenario-$snippet.toml"
      args="${args%@*}$work/$scenario-$snippet.toml"
      where=()
    else
      where=(--scenario "$scenario")
    fi
    # A diverged run exits 3 and still writes its metrics.
    # shellcheck disable=SC2086
    "$ehagp" run "${where[@]}" $args --out "$work/$scenario/$id" > /dev/null 2>&1 || true
  done
done

# 3. The table.
/usr/bin/python3 - "$ehagp" "$work" "$out_md" "${variants[@]}" <<'PY'
import json, sys, pathlib
sys.path.insert(0, "tools")
import record_schema  # noqa: E402  (the metrics' heads, units and scales: `ehagp schema --json`)
ehagp, work, out = sys.argv[1], pathlib.Path(sys.argv[2]), sys.argv[3]
variants = [v.split('|') for v in sys.argv[4:]]
metrics = record_schema.by_name(record_schema.load(ehagp)["metrics"])
columns = [metrics[n] for n in ("rms_error_m", "max_abs_error_m", "rms_u_V", "total_variation_u_V",
                                "rms_disturbance_error", "two_sigma_coverage")]
lines = ["# Results: a GP that learns the disturbance", "",
         "Produced by `tools/results_table.sh` (`make results`); every run is 90 s at 500/100 Hz.",
         "Fitted hyperparameters come from `ehagp fit-gp` on a logged `cobem2019-tuned` run (below; WORK is the script's temporary folder).", ""]
for scenario in ["cobem2019-tuned", "cobem2019-noise", "cobem2019-mismatch"]:
    lines += [f"## {scenario}", "",
              "| variant | " + " | ".join(record_schema.head(c) for c in columns) + " | status |",
              "|---|" + "---:|" * len(columns) + "---|"]
    for vid, label, _ in variants:
        f = work / scenario / vid / "metrics.json"
        if not f.exists():
            lines.append(f"| {label} | " + "— | " * len(columns) + "failed to start |"); continue
        m = json.loads(f.read_text())
        status = f"diverged at t = {m['diverged_time_s']:.2f} s" if m["diverged"] else "completed"
        lines.append(f"| {label} | " + " | ".join(record_schema.shown(c, m[c["name"]]) for c in columns)
                     + f" | {status} |")
    lines.append("")
lines += ["## Reading the table", "",
          "- The label of Algorithm 1 line 16 is d = jerk - f_hat - b_hat u, and on this plant the jerk is",
          "  small next to b_hat u: d is mostly -b_hat u[k-1]. The paper's GP on s averages the last labels,",
          "  which makes it an integral action on u with a lag of about N/2 ticks.",
          "- The held-input prior mean mu = -b_hat u[k-1] (`gp.prior_mean = \"held-input\"`) takes that",
          "  known part out, so the GP learns only the jerk: the tracking error drops to within about",
          "  1.5x of the oracle's, with the same control variation as the paper's GP.",
          "- Features alone (zero prior) make the GP follow -b_hat u as a function of the state: that",
          "  closes a fast loop through x_dot and the control chatters (total variation of u about 50x).",
          "- The nominal model f_hat = -a^T x_hat feeds back a1 x_dot_hat (a1 = 154027 1/s^2) at 100 Hz,",
          "  below the 62.5 Hz hydraulic mode's Nyquist rate: it destabilizes the loop; it is kept as an",
          "  option for faster controllers.",
          "- The 2 sigma coverage stays far below 95% for every GP: the error of d_hat against the true d",
          "  at the applied input is dominated by b_hat (u[k] - u[k-1]), the part of d that the u being",
          "  computed adds and that no estimate made before computing u can know. The fitted band is",
          "  calibrated for the GP's own targets (leave-one-out coverage in the fits below).", ""]
lines += ["## Fitted hyperparameters", ""]
for name in ["feat-zero", "feat-held", "s-held"]:
    lines += [f"### {name}", "", "```", (work / f"{name}.fit.txt").read_text().strip().replace(str(work), "WORK"), "```", ""]
pathlib.Path(out).write_text("\n".join(lines) + "\n")
print("results: wrote", out)
PY
