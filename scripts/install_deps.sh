#!/usr/bin/env bash
# Installs the Debian packages ehagp needs to build, test, benchmark and plot.
# Idempotent: does nothing when every package is present; runs `apt-get update`
# only when something is missing.
set -euo pipefail

packages=(
  build-essential cmake make g++ pkg-config
  libeigen3-dev libtomlplusplus-dev libcli11-dev libsundials-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  nlohmann-json3-dev libfmt-dev libceres-dev libnlopt-cxx-dev
  pybind11-dev python3-pybind11 python3-pytest python3-dask python3-distributed
  python3-dev python3-numpy python3-sklearn python3-matplotlib python3-pandas
  python3-nbclient python3-nbformat python3-ipykernel python3-venv python3-setuptools python3-wheel
  clang libclang-rt-14-dev clang-tidy cppcheck
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ "${#missing[@]}" -eq 0 ]; then
  exit 0
fi

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then sudo_cmd=(sudo); else
    echo "install_deps: missing packages (${missing[*]}) and not root; install them with apt-get" >&2
    exit 1
  fi
fi
# apt's and dpkg's output (hundreds of lines) goes to a log; the terminal gets one line,
# or on a failure the log's last lines.
log="${TMPDIR:-/tmp}/ehagp-install-deps.log"
echo "install_deps: installing ${#missing[@]} Debian packages and their dependencies (log: $log)" >&2
start=$(date +%s)
export DEBIAN_FRONTEND=noninteractive
if ! { "${sudo_cmd[@]}" apt-get update -qq &&
       "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"; } > "$log" 2>&1; then
  echo "install_deps: apt-get failed; the last lines of $log:" >&2
  tail -n 25 "$log" >&2
  exit 1
fi
installed=$(grep -c '^Setting up ' "$log" || true)
echo "install_deps: installed ${missing[*]} ($installed packages with dependencies) in $(( $(date +%s) - start )) s" >&2
