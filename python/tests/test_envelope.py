"""ehagp.envelope equals `ehagp envelope` (issue 22 item 5, docs/envelope.md): the same grid on the
study's plant, the same cells bit for bit, a tuned file's controller run on the study's plant (its
[plant] ignored) and a file for another control rate refused."""

import csv

import pytest

import ehagp

TUNED = """[scenario]
base = "cobem2019-1khz-noisy"

[p_ff]
max_sensitivity = 1.3

[plant]
load_mass_kg = 99.0
"""


def test_envelope_equals_the_cli(tmp_path, cli):
    tuned = tmp_path / "tuned.toml"
    tuned.write_text(TUNED)
    p = cli("envelope", "--scenario", "cobem2019-1khz-noisy", "--controllers", "pid-ff", "--controller-config",
            f"p-ff={tuned}", "--no-figure", "--out", tmp_path / "env")
    assert p.returncode == 0, p.stderr
    with open(tmp_path / "env" / "envelope.csv", newline="") as f:
        expected = list(csv.DictReader(f))

    rows = ehagp.envelope("cobem2019-1khz-noisy", controllers=["pid-ff"], controller_configs={"p-ff": str(tuned)})
    assert len(rows) == len(expected) == 14 * 2
    assert all(r["kappa_coverage"] is None and theirs["kappa_coverage"] == "" for r, theirs in zip(rows, expected))
    for mine, theirs in zip(rows, expected):
        assert (mine["point"], mine["controller"]) == (theirs["point"], theirs["controller"])
        assert mine["status"] == theirs["status"]
        for name in ("amplitude_m", "duration_s", "rms_error_second_half_m", "relative_error", "max_abs_u_V",
                     "tv_u_V_per_s"):
            assert mine[name] == float(theirs[name]), (mine["point"], mine["controller"], name)


def test_the_calibrated_gain_columns_equal_the_cli(cli, tmp_path):
    p = cli("envelope", "--scenario", "cobem2019-1khz-envelope", "--controllers", "smc-gp", "--no-figure", "--out",
            tmp_path / "env")
    assert p.returncode == 0, p.stderr
    with open(tmp_path / "env" / "envelope.csv", newline="") as f:
        expected = list(csv.DictReader(f))
    rows = ehagp.envelope("cobem2019-1khz-envelope", controllers=["smc-gp"])
    for mine, theirs in zip(rows, expected, strict=True):
        for name in ("kappa_coverage", "steady_mean_kappa"):
            assert mine[name] == float(theirs[name]), (mine["point"], name)
        assert 0.9 < mine["kappa_coverage"] < 1.0  # the conformal rule's 95 % (docs/envelope.md)


def test_a_file_for_another_rate_is_refused(tmp_path):
    slow = tmp_path / "slow.toml"
    slow.write_text('[scenario]\nbase = "cobem2019"\n')
    with pytest.raises(ValueError, match="control_rate_hz = 100 Hz, the study runs at 1000 Hz"):
        ehagp.envelope("cobem2019-1khz-noisy", controllers=[], controller_configs={"p-ff": str(slow)})
