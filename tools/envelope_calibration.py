#!/usr/bin/python3
"""Issue 22's targets for the calibrated gain, checked on two envelope studies of one plant (docs/envelope.md).

Usage: /usr/bin/python3 tools/envelope_calibration.py CALIBRATED.csv PAPER.csv [CONTROLLER] [COVERAGE]

CALIBRATED.csv is the envelope.csv of a study with controller.gain_rule = conformal, PAPER.csv the same study with
--set controller.gain_rule=paper. For CONTROLLER (default smc-gp) at every point: the coverage of the observed
residual by kappa (metric kappa_coverage, target COVERAGE = 0.95 within +-0.02), the mean kappa of each rule over
the second half and their ratio (target: >= 30 % below the paper's), and the calibrated rule's steady RMS error
and TV u over the paper rule's (target: equal or better; counted strictly, <= 1, and within EQUAL = 2 %, <= 1.02,
the size of the changes a different noise draw makes). Prints a Markdown table, then the counts. Exit
status 2 for a bad command line or a file without the columns or the controller.
"""
import csv
import math
import sys

EQUAL = 0.02  # ratios within 2 % of 1 count as equal


def fail(message):
    """Exit status 2 with the message on stderr: a bad command line or input file."""
    print(f"envelope_calibration.py: {message}", file=sys.stderr)
    sys.exit(2)


def rows(path, controller):
    """{point: row} for one controller, in the file's order; exits 2 when a column or the controller is missing."""
    table = {}
    try:
        with open(path, newline="") as f:
            for row in csv.DictReader(f):
                if row.get("controller") == controller:
                    table[row["point"]] = row
    except (OSError, KeyError) as e:
        fail(f"{path}: {e}")
    if not table:
        fail(f"{path}: no run of {controller}")
    needed = ("kappa_coverage", "steady_mean_kappa", "rms_error_second_half_m", "tv_u_V_per_s")
    missing = [c for c in needed if c not in next(iter(table.values()))]
    if missing:
        fail(f"{path}: no column {', '.join(missing)} (an envelope.csv of ehagp >= 0.8?)")
    return table


def number(text):
    return float(text) if text else math.nan


def main(argv):
    if len(argv) not in (3, 4, 5):
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        sys.exit(2)
    controller = argv[3] if len(argv) > 3 else "smc-gp"
    try:
        target = float(argv[4]) if len(argv) > 4 else 0.95
    except ValueError:
        fail(f"COVERAGE = {argv[4]!r} is not a number in (0, 1)")
    if not 0.0 < target < 1.0:
        fail(f"COVERAGE = {target} is not allowed: it must be in (0, 1)")
    calibrated = rows(argv[1], controller)
    paper = rows(argv[2], controller)
    print("| reference | coverage | mean kappa: calibrated / paper (m/s^3) | kappa change | RMS ratio | TV u ratio |")
    print("|---|---:|---:|---:|---:|---:|")
    covered = lower = both = both_equal = 0
    for point, c in calibrated.items():
        p = paper.get(point)
        if p is None:
            fail(f"{argv[2]}: no point {point!r}")
        coverage = number(c["kappa_coverage"])
        kc, kp = number(c["steady_mean_kappa"]), number(p["steady_mean_kappa"])
        change = kc / kp - 1.0
        rms = number(c["rms_error_second_half_m"]) / number(p["rms_error_second_half_m"])
        tv = number(c["tv_u_V_per_s"]) / number(p["tv_u_V_per_s"])
        covered += abs(coverage - target) <= 0.02
        lower += change <= -0.30
        both += change <= -0.30 and rms <= 1.0 and tv <= 1.0
        both_equal += change <= -0.30 and rms <= 1.0 + EQUAL and tv <= 1.0 + EQUAL
        print(f"| {point} | {coverage:.3f} | {kc:.4g} / {kp:.4g} | {100 * change:+.0f} % | {rms:.2f} | {tv:.2f} |")
    n = len(calibrated)
    print()
    print(f"{covered} of {n} points with coverage within {target:.2f} +- 0.02; mean kappa >= 30 % below the paper's "
          f"rule at {lower} of {n}, with RMS and TV u equal or better at {both} of {n} (within {100 * EQUAL:.0f} %: "
          f"{both_equal} of {n})")


if __name__ == "__main__":
    main(sys.argv)
