"""Issue 22: the run status and warning lines of the CLI, in Python (RunResult.status,
.warnings, RunWarning), and the envelope in params()."""

import json
import math
import warnings

import pytest

import ehagp


def test_a_saturated_run_warns_like_the_cli(cli, tmp_path):
    # The paper's cosine on the +-10 V amplifier of the rate-aware scenarios: 2.1x outside the envelope.
    with pytest.warns(ehagp.RunWarning) as caught:
        r = ehagp.run("cobem2019-1khz-noisy", "smc-gp", simulation__duration_s=20.0)
    assert r.status == r.metrics["status"] == "completed, inaccurate, saturates"
    assert [str(w.message) for w in caught] == r.warnings
    assert "outside the actuator's envelope" in r.warnings[0]
    assert r.metrics["reference_envelope_ratio"] > 1.5  # 20 s of the 30 s cosine: 36 mm/s retracting at t = 20 s
    p = cli("run", "--scenario", "cobem2019-1khz-noisy", "--controller", "smc-gp", "--set",
            "simulation.duration_s=20", "--out", tmp_path / "r")
    assert p.returncode == 0, p.stderr
    printed = [line.removeprefix("warning: ") for line in p.stderr.splitlines() if line.startswith("warning: ")]
    assert printed == r.warnings
    assert json.loads((tmp_path / "r" / "metrics.json").read_text())["status"] == r.status


def test_a_clean_run_does_not_warn():
    with warnings.catch_warnings():
        warnings.simplefilter("error", ehagp.RunWarning)
        r = ehagp.run("cobem2019-1khz-noisy", "smc-gp", trajectory__period_s=10.0 / 3.0,
                      trajectory__amplitude_m=0.00526, simulation__duration_s=30.0)
    assert r.status == "completed" and r.warnings == []


def test_params_carry_the_envelope():
    p = ehagp.params("cobem2019")
    assert p["u_max_V"] == 10.0  # no limit in the scenario: a real amplifier's assumed
    assert math.isclose(p["v_max_retract"] * 1e3, 19.8, abs_tol=0.05)
    assert math.isclose(p["A_max_1hz"], p["v_max_retract"] / (2 * math.pi), rel_tol=1e-12)
