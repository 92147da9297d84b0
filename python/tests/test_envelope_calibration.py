"""tools/envelope_calibration.py (issue 22's calibrated-gain targets, docs/envelope.md) on two hand-written
envelope.csv files whose verdicts are worked out by hand below, and its refusals (exit status 2)."""

import csv
import subprocess
import sys

import pytest

COLUMNS = ["point", "controller", "rms_error_second_half_m", "tv_u_V_per_s", "kappa_coverage", "steady_mean_kappa"]


def write(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(COLUMNS)
        w.writerows(rows)
    return path


@pytest.fixture
def run(source_dir):
    tool = source_dir / "tools" / "envelope_calibration.py"
    return lambda *args: subprocess.run([sys.executable, str(tool), *map(str, args)], capture_output=True, text=True,
                                        check=False)


def test_verdicts_by_hand(tmp_path, run):
    # a: coverage 0.95 (in), kappa 10 vs 100 (-90 %), RMS and TV equal: every target.
    # b: coverage 0.92 (out by 0.03), kappa 80 vs 100 (-20 %: not 30 % below), RMS better.
    # c: coverage 0.969 (in), kappa 7 vs 10 (-30 %, counted), RMS 1.01x (equal within 2 %, not strictly), TV better.
    calibrated = write(tmp_path / "cal.csv", [
        ["a", "smc-gp", "1e-6", "50", "0.95", "10"],
        ["b", "smc-gp", "1e-6", "50", "0.92", "80"],
        ["c", "smc-gp", "1.01e-6", "40", "0.969", "7"],
        ["a", "p-ff", "1e-7", "50", "", ""],
    ])
    paper = write(tmp_path / "paper.csv", [
        ["a", "smc-gp", "1e-6", "50", "0.999", "100"],
        ["b", "smc-gp", "2e-6", "50", "0.999", "100"],
        ["c", "smc-gp", "1e-6", "50", "0.999", "10"],
    ])
    p = run(calibrated, paper)
    assert p.returncode == 0, p.stderr
    assert "| a | 0.950 | 10 / 100 | -90 % | 1.00 | 1.00 |" in p.stdout
    assert "| c | 0.969 | 7 / 10 | -30 % | 1.01 | 0.80 |" in p.stdout
    assert p.stdout.strip().splitlines()[-1] == (
        "2 of 3 points with coverage within 0.95 +- 0.02; mean kappa >= 30 % below the paper's rule at 2 of 3, "
        "with RMS and TV u equal or better at 1 of 3 (within 2 %: 2 of 3)")


def test_refusals_exit_2(tmp_path, run):
    good = write(tmp_path / "good.csv", [["a", "smc-gp", "1e-6", "50", "0.95", "10"]])
    for args, said in (((good,), "Usage"), ((good, tmp_path / "missing.csv"), "missing.csv"),
                       ((good, good, "pid-ff"), "no run of pid-ff"), ((good, good, "smc-gp", "1.5"), "(0, 1)")):
        p = run(*args)
        assert p.returncode == 2, args
        assert said in p.stderr, p.stderr
