#!/usr/bin/env bash
# Runs the shipped studies of configs/sweeps/ and regenerates the tables,
# figures and throughput numbers of docs/experiments.md (between its
# <!-- begin:NAME --> / <!-- end:NAME --> markers; the prose is kept).
#   tools/run_experiments.sh [path/to/ehagp]     (default build/release/bin/ehagp)
# Results go to out/experiments/<study>/ (runs.csv, summary.json), figures to
# docs/figures/sweeps/<study>/. Needs Debian's /usr/bin/python3 with matplotlib.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${1:-$root/build/release/bin/ehagp}
out=$root/out/experiments
doc=$root/docs/experiments.md
[[ -x $bin ]] || { echo "run_experiments: $bin not found: build first (make build)" >&2; exit 2; }

rm -rf "$out"
mkdir -p "$out"
for study in noise mismatch gp_window; do
  echo "run_experiments: $study" >&2
  "$bin" sweep "$root/configs/sweeps/$study.toml" --out "$out/$study" --quiet >"$out/$study.md" 2>"$out/$study.log"
  rm -rf "$root/docs/figures/sweeps/$study"
  /usr/bin/python3 "$root/tools/plot_sweep.py" "$out/$study" --out "$root/docs/figures/sweeps/$study" \
    --ehagp "$bin" >&2
done
load="$(cut -d' ' -f1 /proc/loadavg) on $(nproc) cores"
for jobs in 1 2; do
  echo "run_experiments: throughput on $jobs jobs" >&2
  "$bin" sweep "$root/configs/sweeps/throughput.toml" --out "$out/throughput_$jobs" --jobs "$jobs" --quiet \
    >/dev/null 2>"$out/throughput_$jobs.log"
done

/usr/bin/python3 - "$doc" "$out" "$root" "$load" <<'PY'
import pathlib, re, sys
doc, out, root, load = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3]), sys.argv[4]
blocks = {}
for study in ("noise", "mismatch", "gp_window"):
    log = (out / f"{study}.log").read_text().strip().splitlines()
    figs = sorted((root / "docs/figures/sweeps" / study).glob("*.png"))
    text = (out / f"{study}.md").read_text().rstrip() + "\n\n"
    text += "".join(f"![{f.stem}](figures/sweeps/{study}/{f.name})\n" for f in figs)
    text += f"\n<sub>`{log[0]}`</sub>\n" if log else ""
    blocks[study] = text
rows = []
for jobs in (1, 2):
    line = next(l for l in (out / f"throughput_{jobs}.log").read_text().splitlines() if "runs/s" in l)
    m = re.search(r"ran (\d+) runs in ([\d.]+) s on (\d+) jobs \(([\d.]+) runs/s\)", line)
    rows.append(f"| {m.group(3)} | {m.group(1)} | {m.group(2)} | {m.group(4)} | {float(m.group(4)) / int(m.group(3)):.1f} |")
blocks["throughput"] = ("| jobs | runs | wall time (s) | runs/s | runs/s per job |\n|---:|---:|---:|---:|---:|\n"
                        + "\n".join(rows) + f"\n\nLoad average when measured: {load}.\n")
text = doc.read_text()
for name, body in blocks.items():
    pattern = re.compile(rf"(<!-- begin:{name} -->\n).*?(<!-- end:{name} -->)", re.S)
    if not pattern.search(text):
        sys.exit(f"run_experiments: {doc} has no <!-- begin:{name} --> ... <!-- end:{name} --> block")
    text = pattern.sub(lambda m: m.group(1) + body + m.group(2), text)
doc.write_text(text)
print(f"run_experiments: updated {doc}", file=sys.stderr)
PY
